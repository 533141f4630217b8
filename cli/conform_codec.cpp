#include <stdexcept>

#include "cli/conform.h"

namespace ghostball::cli {

ConformReport conformCodec(const nlohmann::json& fixture) {
  (void)fixture;
  throw std::runtime_error("codec fixtures need the codecs, which are not implemented yet");
}

}  // namespace ghostball::cli
