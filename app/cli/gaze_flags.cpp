#include "gaze_flags.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "core/gaze/natural/natural_params.h"
#include "core/gaze/thesis_params.h"
#include "core/io/number_parse.h"

namespace glance::cli {

void add_gaze_options(std::set<std::string>& options) {
  for (const ThesisParamInfo& row : thesis_param_table()) options.insert(row.flag);
  for (const char* name : {"model", "head-forward", "head-up"}) options.insert(name);
  for (const NaturalParamInfo& row : natural_param_table()) options.insert(row.flag);
}

bool parse_axis(const std::string& text, glm::dvec3& out) {
  std::string t = text;
  double sign = 1.0;
  if (t.size() == 2 && (t[0] == '+' || t[0] == '-')) {
    sign = t[0] == '-' ? -1.0 : 1.0;
    t = t.substr(1);
  }
  if (t.size() == 1) {
    const char c = static_cast<char>(t[0] | 0x20);
    if (c < 'x' || c > 'z') return false;
    out = glm::dvec3(0.0);
    out[c - 'x'] = sign;
    return true;
  }
  double v[3];
  std::size_t pos = 0;
  for (int i = 0; i < 3; ++i) {
    std::size_t end = text.find(',', pos);
    if ((i < 2) != (end != std::string::npos)) return false;
    std::string item = text.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    if (!parse_double(item, v[i])) return false;
    pos = end + 1;
  }
  out = glm::dvec3(v[0], v[1], v[2]);
  return glm::dot(out, out) > 0;
}

bool read_gaze_params(Args& args, GazeParams& p, std::string& error) {
  for (const ThesisParamInfo& row : thesis_param_table())
    if (!args.number(row.flag, row.default_value, p.*row.member)) {
      error = args.error();
      return false;
    }
  for (const NaturalParamInfo& row : natural_param_table())
    if (!args.number(row.flag, row.default_value, p.natural.*row.member)) {
      error = args.error();
      return false;
    }
  const std::string model_name = args.get_or("model", "thesis");
  auto model = parse_gaze_model(model_name);
  if (!model) {
    error = "--model: unknown model '" + model_name + "' (thesis, natural)";
    return false;
  }
  p.model = *model;
  if (auto v = args.get("head-forward"); v && !parse_axis(*v, p.forward_axis)) {
    error = "--head-forward: expected x,y,z or +x/-x/+y/-y/+z/-z, got '" + *v + "'";
    return false;
  }
  if (auto v = args.get("head-up"); v && !parse_axis(*v, p.up_axis)) {
    error = "--head-up: expected x,y,z or +x/-x/+y/-y/+z/-z, got '" + *v + "'";
    return false;
  }
  error = validate_params(p);
  return error.empty();
}

}  // namespace glance::cli
