// JSON values as text for the files divesim writes (metrics.json, a sweep's summary.json).
#pragma once

#include <string>
#include <string_view>

namespace divesim::common {

// s as a JSON string, quotes included: '"' and '\' escaped, \b \f \n \r \t in their short forms,
// every other control character (below 0x20) as \u00XX. Bytes from 0x20 up pass through as they are
// (UTF-8 stays UTF-8).
std::string json_string(std::string_view s);

// v as a JSON number that reads back to the same double (format_number); null when v is not finite,
// which JSON cannot hold.
std::string json_number(double v);

}  // namespace divesim::common
