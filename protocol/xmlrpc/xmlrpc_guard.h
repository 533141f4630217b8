// What must not reach xmlrpc-c's parser. Debian 12's xmlrpc-c (1.33.14) crashes (a bad format
// argument in its own fault message) on any <i8> whose text is not a valid 64-bit integer —
// found by fuzz_xmlrpc. FastFiz's API (spec §14) has no i8 anywhere, so the server (calls) and
// the client (responses) refuse a body naming one before the library sees it; likewise DTDs
// (their entities can expand to such an element) and NUL bytes (another encoding could hide
// one). Only the element name is looked for, which XML cannot write in any other form; a false
// positive (the text "i8>" after a colon inside a string) costs that body a refusal, nothing more.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace ghostball::protocol::xmlrpc {

// Why `body` is refused, or nothing when it may be parsed.
std::optional<std::string> xmlRpcHazard(std::string_view body);

}  // namespace ghostball::protocol::xmlrpc
