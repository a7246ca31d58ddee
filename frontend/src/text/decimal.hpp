// Numbers as written, read exactly: "0.1625" is 13/80, not the double nearest it, for the .sym
// resolver and the URDF reader alike.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string_view>

namespace singc {

/// What text may hold: a number token of the .sym language, which its lexer has checked to be
/// digits, a point and an exponent as a finite double; or a URDF attribute's number, checked
/// here: a sign allowed, the whole text one number, its exponent within [-300, 300].
enum class DecimalSyntax { token, attribute };

/// The number exactly, or nullopt when the text is none (or one whose exact value no double
/// holds, as 0e99999999999's exponent: that would be an integer of a billion digits).
std::optional<GiNaC::numeric> exact_decimal(std::string_view text, DecimalSyntax syntax);

}  // namespace singc
