#include <stdexcept>

#include "cli/conform.h"

namespace ghostball::cli {

ConformReport conformRules(const nlohmann::json& fixture) {
  (void)fixture;
  throw std::runtime_error("rules fixtures need the rules library, which is not implemented yet");
}

}  // namespace ghostball::cli
