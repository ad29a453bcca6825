#pragma once
// Values quoted in error messages, cut short: a message is one line a person
// reads, and a hostile input (a 100 MB array where a number belongs) must not
// turn it into 100 MB. As the PGM reader does with its tokens, the start is
// kept, control characters become '?', and "..." plus the full length say
// that there was more.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

namespace bm::cli {

inline constexpr std::size_t kQuotedChars = 60;

// text when it has at most kQuotedChars characters, else its first
// kQuotedChars followed by "... (<n> characters)"; control characters as '?'.
std::string shortened(const std::string& text);

// value as JSON text, shortened the same way, without ever writing out more
// than the part shown: a long array reads "[1,2,3,... (an array of 5000000
// values)", a long string "\"abc... (a string of 123456789 characters)".
std::string shortened_json(const nlohmann::json& value);

}  // namespace bm::cli
