// Explicit instantiation of the protocol for every compatible model of one normal law (one file per
// normal law, so the models compile in parallel). The compatibility rules prune the list at compile time.
#pragma once

#include "protocol.hpp"

#define SOILDEM_PROTOCOL(N, T, C, R)                                                                      \
    template ReposeResult run_protocol<                                                                    \
        CombinationOf<NormalKind::N, TangentialKind::T, CohesionKind::C, RollingKind::R>>(                 \
        const ReposeConfig&, const ProgressFn&, double);
#define SOILDEM_PROTOCOL_ROLLING(NK, TK, CK) \
    SOILDEM_PROTOCOL(NK, TK, CK, None) SOILDEM_PROTOCOL(NK, TK, CK, A) SOILDEM_PROTOCOL(NK, TK, CK, C)
#define SOILDEM_PROTOCOL_COHESION(NK, TK) \
    SOILDEM_PROTOCOL_ROLLING(NK, TK, None) SOILDEM_PROTOCOL_ROLLING(NK, TK, Constant) SOILDEM_PROTOCOL_ROLLING(NK, TK, Linear)
