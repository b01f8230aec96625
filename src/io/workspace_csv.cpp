// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/io/workspace_csv.h"

#include <iomanip>
#include <sstream>

namespace mcdpr::io {

std::string WorkspaceCsv(const WorkspaceGrid& g, const std::function<bool()>& keep_going) {
  std::ostringstream s;
  // The precision of `mcdpr evaluate --format csv`, so that both print the same mu.
  s << std::setprecision(10) << "x_m,y_m,z_m,mu_N\n";
  for (int i = 0; i < g.xs.size(); ++i) {
    if (keep_going && !keep_going()) break;
    for (int k = 0; k < g.ys.size(); ++k) {
      s << g.xs[i] << "," << g.ys[k] << "," << g.z << "," << g.margin(i, k) << "\n";
    }
  }
  return s.str();
}

}  // namespace mcdpr::io
