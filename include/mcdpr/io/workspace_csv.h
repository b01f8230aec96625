// SPDX-License-Identifier: BSD-3-Clause
// workspace.csv of `mcdpr workspace`: one row per grid point, x outer and y inner,
// `x_m,y_m,z_m,mu_N` (F0, m; N; -inf where some base tips whatever its tension).
#pragma once

#include <functional>
#include <string>

#include "mcdpr/wrench/workspace_map.h"

namespace mcdpr::io {

// `keep_going` is asked before each x of the grid; when it says stop, the text so far is returned.
std::string WorkspaceCsv(const WorkspaceGrid& grid, const std::function<bool()>& keep_going = {});

}  // namespace mcdpr::io
