#pragma once
// Numbers in messages: the shortest text that reads back to exactly the same double, so an error
// quotes the value a file or scene really holds ("0.1", not "0.10000000000000001"). One
// definition for every module that reports numbers (scene keys, volume file coordinates).
#include <charconv>
#include <string>

namespace voxsurf {

/// Shortest text that reads back to exactly `v` ("0.5", "16384", "inf", "nan").
inline std::string formatNumber(double v) {
  char buf[32];  // the longest shortest form of a double is 24 characters
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace voxsurf
