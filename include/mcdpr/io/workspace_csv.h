// workspace.csv of `mcdpr workspace`: one row per grid point, x outer and y inner,
// `x_m,y_m,z_m,mu_N` (F0, m; N; -inf where some base tips whatever its tension).
#pragma once

#include <string>

#include "mcdpr/wrench/workspace_map.h"

namespace mcdpr::io {

std::string WorkspaceCsv(const WorkspaceGrid& grid);

}  // namespace mcdpr::io
