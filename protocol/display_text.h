// Text that a peer chose and others will see: agent names, owners, configs, tournament names.
// They reach terminals (results tables, logs), the viewer and other agents, so a name must not
// be able to move the cursor, forge a line, recolour a terminal or reorder what follows it.
// One rule for every path a name can take (register_agent, the admin commands, the CLI
// subcommands on the file, XML-RPC), and one escape for printing names already in old records.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace ghostball::protocol {

// Names are at most this long (bytes of UTF-8), as FastFiz's agent table allows.
inline constexpr std::size_t kMaxDisplayNameBytes = 64;

// Why `s` cannot be shown as a name, or nullopt if it can: it must be valid UTF-8 of
// [min_bytes, max_bytes] bytes without C0 controls (U+0000..U+001F), DEL, C1 controls
// (U+0080..U+009F), bidirectional overrides, embeddings and isolates (U+202A..U+202E,
// U+2066..U+2069), directional marks (U+200E, U+200F, U+061C) or the line and paragraph
// separators (U+2028, U+2029). `what` names the field in the message ("name").
std::optional<std::string> displayTextProblem(std::string_view s, std::string_view what,
                                              std::size_t min_bytes = 1,
                                              std::size_t max_bytes = kMaxDisplayNameBytes);

// `s` with every character displayTextProblem refuses (and every invalid UTF-8 byte, and the
// backslash) written as an escape: \xNN for a byte, \u{NNNN} for a code point, \\ for '\'.
// Printable names come out unchanged; what is printed can never be a control sequence.
std::string escapeForDisplay(std::string_view s);

}  // namespace ghostball::protocol
