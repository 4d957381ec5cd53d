#include "core/kinematics/dof.h"

#include <array>
#include <cctype>

namespace glance {

namespace {
constexpr std::array<std::string_view, 7> kNames = {"rx", "ry", "rz", "tx", "ty", "tz", "l"};
}

std::optional<Dof> parse_dof(std::string_view word) {
  if (word.empty() || word.size() > 2) return std::nullopt;
  char lower[2] = {0, 0};
  for (size_t i = 0; i < word.size(); ++i)
    lower[i] = static_cast<char>(std::tolower(static_cast<unsigned char>(word[i])));
  std::string_view w(lower, word.size());
  for (size_t i = 0; i < kNames.size(); ++i)
    if (kNames[i] == w) return static_cast<Dof>(i);
  return std::nullopt;
}

std::string_view dof_name(Dof dof) { return kNames[static_cast<size_t>(dof)]; }

}  // namespace glance
