#include "protocol/xmlrpc/xmlrpc_guard.h"

namespace ghostball::protocol::xmlrpc {

std::optional<std::string> xmlRpcHazard(std::string_view body) {
  if (body.find('\0') != std::string_view::npos) return "NUL byte in the body";
  if (body.find("<!DOCTYPE") != std::string_view::npos) return "DTDs are not accepted";
  for (std::size_t p = body.find("i8"); p != std::string_view::npos; p = body.find("i8", p + 1)) {
    if (p == 0 || p + 2 >= body.size()) continue;
    const char before = body[p - 1];
    const char after = body[p + 2];
    const bool name_start = before == '<' || before == '/' || before == ':';
    const bool name_end = after == '>' || after == '/' || after == ' ' || after == '\t' ||
                          after == '\r' || after == '\n';
    if (name_start && name_end) return "i8 values are not accepted (FastFiz's API has none)";
  }
  return std::nullopt;
}

}  // namespace ghostball::protocol::xmlrpc
