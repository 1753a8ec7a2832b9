// Placeholder until the validator lands; see validator.hpp.
#include "taut/core/validator.hpp"
#include "taut/core/status.hpp"
namespace taut {
ValidationReport validate(const Grid&, const std::vector<Trajectory>&, const std::vector<double>&,
                          const ValidatorOptions&) {
  throw Error(Code::InternalError, "validate: not implemented yet");
}
std::optional<PairConflict> check_pair(const Trajectory&, const Trajectory&, double, double) {
  throw Error(Code::InternalError, "check_pair: not implemented yet");
}
}  // namespace taut
