#pragma once
// Degrees of freedom an Acclaim bone or root can carry, in the ASF's spelling.

#include <cstdint>
#include <optional>
#include <string_view>

namespace glance {

enum class Dof : std::uint8_t { rx, ry, rz, tx, ty, tz, l };

// Parses "rx".."l" (case-insensitive, as roots write "TX"); nullopt for anything else.
std::optional<Dof> parse_dof(std::string_view word);
// The lower-case ASF spelling of a dof.
std::string_view dof_name(Dof dof);
inline bool is_rotation(Dof d) { return d <= Dof::rz; }
inline bool is_translation(Dof d) { return d >= Dof::tx && d <= Dof::tz; }
// 0, 1, 2 for the x, y, z axis of a rotation or translation dof.
inline int dof_axis(Dof d) { return static_cast<int>(d) % 3; }

}  // namespace glance
