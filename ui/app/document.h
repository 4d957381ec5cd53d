#pragma once
// The viewer's document: the loaded scene (core/scene) and everything the user changes in it,
// behind one edit interface with undo and redo. Every change to what the gaze depends on
// (parameters, character targets, the environment) goes through edit(), so it can be undone,
// and bumps revision() so the evaluation knows to rebuild. No FLTK: tests drive it alone.

#include <functional>
#include <string>
#include <vector>

#include "core/gaze/gaze_params.h"
#include "core/io/environment.h"
#include "core/scene/scene.h"
#include "core/scene/scene_loader.h"
#include "core/util/error.h"

namespace glance::ui {

// What kind of file a path names, from its extension (case-insensitive).
enum class FileKind { skeleton, motion, environment, scene, unknown };
FileKind file_kind(const std::string& path);

// The file name without its folders ("walk.amc" for "/a/b/walk.amc").
std::string base_name(const std::string& path);

// The part of the document an edit may change; undo restores it whole.
struct DocumentState {
  GazeParams all_params;           // the parameters for all characters
  std::vector<GazeParams> params;  // each character's own
  bool character_targets = true;   // SceneOptions::character_targets
  Environment environment;         // the objects, as keyed
};

class Document {
 public:
  Document();

  // Opens files as one change of the scene (all or nothing): a .scene alone replaces
  // everything; an ASF, AMC or environment replaces that part and keeps the others (opening a
  // skeleton reloads the current motion against it). Fails, leaving the document as it was,
  // on an unknown kind of file, a .scene among other files, an AMC without a skeleton, a
  // motion without frames, or any load error. A new document starts a new undo history.
  Expected<void> open_files(const std::vector<std::string>& paths);

  const Scene& scene() const { return scene_; }
  const SceneFiles& files() const { return files_; }
  bool has_motion() const { return scene_.has_motion(); }
  int frame_count() const { return scene_.frame_count(); }
  double fps() const { return scene_.fps; }

  // The parameters of character c, or those for all characters when c < 0.
  const GazeParams& params(int c) const;
  const DocumentState& state() const { return state_; }

  // --- The edit interface. Each edit is one undo step, labelled for menus. ---
  // Applies `change` to a copy of the state; fails (nothing changed, nothing recorded) when
  // `change` returns an error or the new parameters are invalid.
  Expected<void> edit(const std::string& label,
                      const std::function<Expected<void>(DocumentState&)>& change);
  // Sets the parameters of character c (c < 0: of all characters, replacing each one's). The
  // frame rate belongs to the whole scene: a new fps applies to every character.
  Expected<void> set_params(int c, const GazeParams& params);
  Expected<void> set_character_targets(bool on);

  bool can_undo() const { return undo_at_ > 0; }
  bool can_redo() const { return undo_at_ < history_.size(); }
  // The label of the edit undo() or redo() would revert or repeat ("" when none).
  std::string undo_label() const;
  std::string redo_label() const;
  bool undo();
  bool redo();
  // How many steps undo keeps (the oldest go first).
  static constexpr std::size_t kUndoDepth = 1000;

  // Whether the document differs from what was last loaded or saved (exports and saves call
  // mark_saved()); undoing back to that point clears it. A scene without a motion has nothing
  // to export, so it is never modified.
  bool modified() const { return has_motion() && undo_at_ != saved_at_; }
  void mark_saved() { saved_at_ = undo_at_; }
  // Increases on every load and every change of what the gaze depends on.
  long revision() const { return revision_; }

 private:
  struct Step {
    std::string label;
    DocumentState before, after;
  };
  // Puts `state` into the scene (parameters, options, environment) and resamples.
  void apply(const DocumentState& state);

  Scene scene_;
  SceneFiles files_;
  DocumentState state_;
  std::vector<Step> history_;
  std::size_t undo_at_ = 0;   // history_[0, undo_at_) are done
  std::size_t saved_at_ = 0;  // undo_at_ when last saved; kNever once that point is gone
  static constexpr std::size_t kNever = static_cast<std::size_t>(-1);
  long revision_ = 0;
};

}  // namespace glance::ui
