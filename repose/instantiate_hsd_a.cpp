#include "instantiate.hpp"
namespace soildem {
SOILDEM_PROTOCOL_COHESION(HSD, None)
SOILDEM_PROTOCOL_ROLLING(HSD, None, JKR)
SOILDEM_PROTOCOL_COHESION(HSD, Linear)
SOILDEM_PROTOCOL_ROLLING(HSD, Linear, JKR)
}  // namespace soildem
