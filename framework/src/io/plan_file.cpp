// Placeholder until the plan file lands; see plan_file.hpp.
#include "taut/io/plan_file.hpp"
#include "taut/core/status.hpp"
namespace taut {
std::string plan_to_json(const PlanFile&) { throw Error(Code::InternalError, "not implemented yet"); }
void write_plan_file(const PlanFile&, const std::string&) { throw Error(Code::InternalError, "not implemented yet"); }
PlanFile read_plan_file(const std::string&) { throw Error(Code::InternalError, "not implemented yet"); }
void write_file_atomically(const std::string&, const std::string&) { throw Error(Code::InternalError, "not implemented yet"); }
}  // namespace taut
