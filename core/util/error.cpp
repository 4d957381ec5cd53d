#include "core/util/error.h"

namespace glance {

std::string Error::str() const {
  if (file.empty()) return message;
  if (line <= 0) return file + ": " + message;
  return file + ":" + std::to_string(line) + ": " + message;
}

}  // namespace glance
