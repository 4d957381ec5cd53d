#pragma once
// The viewer's exports: every row of the core output list (core/output), computed by the same
// augment run and written by the same guard and atomic write as glance-cli augment, so both
// give the same bytes. No FLTK: questions and errors go through Dialogs.

#include <string>
#include <vector>

#include "core/output/output_files.h"
#include "core/output/output_formats.h"
#include "ui/app/dialogs.h"
#include "ui/app/document.h"

namespace glance::ui {

class Exports {
 public:
  // Both must outlive the exports.
  Exports(Document& document, Dialogs& dialogs) : document_(document), dialogs_(dialogs) {}

  // Writes `format`'s output for the loaded clip to `path`, and the output of the row it
  // needs (OutputFormat::needs) beside it: `path`'s stem with that row's suffix (the ASF with
  // eye bones and its AMC). With a .scene, writes every character's files of every format
  // into the folder of `path` instead (export_scene(); the ASF is not among them).
  // Refuses an input, asks before replacing, writes atomically; false on any failure or
  // refusal (the dialog says why). A success marks the document saved.
  bool export_format(const OutputFormat& format, const std::string& path);
  // Every character's "<name><suffix>" of every format into `dir` (created if missing), as
  // glance-cli augment --scene --out-dir names them; asks once before replacing.
  bool export_scene(const std::string& dir);

 private:
  bool write(const std::vector<OutputFile>& outputs, const std::string& dir);
  void alert(const std::string& message) const;

  Document& document_;
  Dialogs& dialogs_;
};

}  // namespace glance::ui
