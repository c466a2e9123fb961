#pragma once
// The actuator layer (docs/method.md §5, §8): the ideal actuator and the parametric SEA of paper Eq. 10, with the
// physical parameters of Eqs. 4–9.

#include "seareq/actuator/ideal.hpp"
#include "seareq/actuator/physical.hpp"
#include "seareq/actuator/sea.hpp"
