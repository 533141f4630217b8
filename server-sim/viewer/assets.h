// The viewer's page and scripts, compiled into the binary (embed_assets.cmake generates the
// table from server-sim/viewer/*.{html,js,css} at build time), so the server runs from anywhere.
#pragma once

#include <string_view>

namespace ghostball::server::viewer {

struct Asset {
  std::string_view name;  // file name, e.g. "viewer.js"
  std::string_view content_type;
  std::string_view bytes;
};

// nullptr if there is no such asset.
const Asset* findAsset(std::string_view name);

}  // namespace ghostball::server::viewer
