// printf-style formatting of one number into a std::string (the reports' figures).
#pragma once

#include <cstdio>
#include <string>

namespace soildem {

/// `format` has one conversion for `x`, e.g. "%.2f".
inline std::string fmt(const char* format, double x) {
    char b[64];
    std::snprintf(b, sizeof b, format, x);
    return b;
}

}  // namespace soildem
