#pragma once

// Base64 (RFC 4648, section 4: the standard alphabet with '=' padding), for binary data inside
// an HTML page, where the browser's atob() reads it.

#include <cstdint>
#include <string>
#include <vector>

namespace flypath::viewer {

std::string base64Encode(const std::vector<std::uint8_t>& bytes);

}  // namespace flypath::viewer
