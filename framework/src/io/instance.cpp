// Placeholder until the instance builders land; see instance.hpp.
#include "taut/io/instance.hpp"
#include "taut/core/status.hpp"
namespace taut {
Query query_from_scenario(const Grid&, const Scenario&, int, double) { throw Error(Code::InternalError, "not implemented yet"); }
Query random_query(const Grid&, int, double, std::uint64_t, int) { throw Error(Code::InternalError, "not implemented yet"); }
std::vector<int> connected_components(const Grid&, int) { throw Error(Code::InternalError, "not implemented yet"); }
}  // namespace taut
