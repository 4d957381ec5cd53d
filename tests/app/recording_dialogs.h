#pragma once
// Dialogs for tests: they record what the viewer said and answer at once, never blocking.

#include <optional>
#include <string>
#include <vector>

#include "ui/app/dialogs.h"

namespace glance::test {

struct RecordingDialogs {
  std::vector<std::string> alerts;
  std::vector<std::string> questions;
  bool answer = true;                    // what confirm() replies
  std::string next_file;                 // what choose_file() returns
  std::vector<bool> file_saves;          // the `save` flag of each choose_file() call
  std::optional<std::string> next_text;  // what ask_text() returns

  ui::Dialogs make() {
    ui::Dialogs d;
    d.alert = [this](const std::string& m) { alerts.push_back(m); };
    d.confirm = [this](const std::string& q) {
      questions.push_back(q);
      return answer;
    };
    d.choose_file = [this](const std::string&, const std::string&, bool save) {
      file_saves.push_back(save);
      return next_file;
    };
    d.ask_text = [this](const std::string& q, const std::string&) {
      questions.push_back(q);
      return next_text;
    };
    return d;
  }
};

// Reads a whole file ("" when missing).
std::string slurp(const std::string& path);
// Runs a shell command; its exit status.
int run(const std::string& command);
// A fresh, empty temporary directory for one test.
std::string temp_dir(const std::string& name);

}  // namespace glance::test
