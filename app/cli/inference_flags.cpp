#include "inference_flags.h"

namespace glance::cli {

std::string apply_inference_flags(const Args& args, bool batch, GazeParams& p) {
  if (!args.has("infer-gaze")) {
    for (const char* flag : {"adjust-head", "out-env"})
      if (args.has(flag)) return std::string("--") + flag + " needs --infer-gaze";
    return "";
  }
  if (batch) return "--infer-gaze cannot be used with --batch";
  if (args.get("model") && p.model != GazeModel::natural)
    return "--infer-gaze gazes with the natural model: leave out --model " +
           std::string(gaze_model_name(p.model));
  p.model = GazeModel::natural;
  const bool adjust = args.has("adjust-head");
  if (args.get("keep-head") && (p.natural.keep_head != 0.0) == adjust)
    return adjust ? "--adjust-head and --keep-head 1 contradict each other"
                  : "--infer-gaze keeps the captured head: for the model's head turn use "
                    "--adjust-head, not --keep-head 0";
  p.natural.keep_head = adjust ? 0.0 : 1.0;
  return "";
}

}  // namespace glance::cli
