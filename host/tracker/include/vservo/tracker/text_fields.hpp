#pragma once
// The lexical pieces the tracker's text formats share (.cao models, .pos poses, correspondence
// files): blanks, trimming, strict locale-independent numbers, and a safe excerpt of bad input for
// error messages.
#include <string>
#include <string_view>

namespace vservo::tracker {

bool is_blank(char c);
std::string_view trim(std::string_view s);

// std::from_chars (locale-independent, no allocation, nothing may follow the number) plus the
// leading '+' that ViSP's iostream reading accepts. "nan" and "inf" parse: callers that need finite
// values refuse them with their own message; an out-of-range literal such as 1e999 fails here.
bool parse_integer(std::string_view s, long long& value);
bool parse_number(std::string_view s, double& value);

// A piece of the input, safe to put in a message: quoted, at most 40 characters, unprintable bytes
// as '?', "..." when cut.
std::string quoted_excerpt(std::string_view s);

}  // namespace vservo::tracker
