// lecosim::coupler - everything of the exchange layer in one include.
#pragma once

#include "lecosim/coupler/averaging.hpp"
#include "lecosim/coupler/coupling.hpp"
#include "lecosim/coupler/drag.hpp"
#include "lecosim/coupler/error.hpp"
#include "lecosim/coupler/exchange.hpp"
#include "lecosim/coupler/block_exchange.hpp"
#include "lecosim/coupler/geometry.hpp"
#include "lecosim/coupler/grid.hpp"
#include "lecosim/coupler/porosity.hpp"
#include "lecosim/coupler/registry.hpp"
#include "lecosim/coupler/smoothing.hpp"
#include "lecosim/coupler/span.hpp"
