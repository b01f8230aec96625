// SPDX-License-Identifier: BSD-3-Clause
// The layer check refuses this include: planning is below orchestration (cmake/Layers.cmake).
#include "mcdpr/orchestration/replanner.h"
