// Placeholder until the readers land; see movingai.hpp.
#include "taut/io/movingai.hpp"
#include "taut/core/status.hpp"
namespace taut {
Grid read_movingai_map(const std::string&) { throw Error(Code::InternalError, "not implemented yet"); }
Grid parse_movingai_map(const std::string&, const std::string&) { throw Error(Code::InternalError, "not implemented yet"); }
void write_movingai_map(const Grid&, const std::string&) { throw Error(Code::InternalError, "not implemented yet"); }
Scenario read_scenario(const std::string&) { throw Error(Code::InternalError, "not implemented yet"); }
Scenario parse_scenario(const std::string&, const std::string&) { throw Error(Code::InternalError, "not implemented yet"); }
}  // namespace taut
