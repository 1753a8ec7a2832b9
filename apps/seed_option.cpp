#include "seed_option.hpp"

#include <string>

namespace taut::cli {

CLI::Validator non_negative_integer() {
  return CLI::Validator(
      [](std::string& s) {
        const bool digits = !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
        return digits ? std::string() : "'" + s + "' must be a non-negative integer";
      },
      "UINT", "non-negative");
}

}  // namespace taut::cli
