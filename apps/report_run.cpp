// SPDX-License-Identifier: BSD-3-Clause
#include "report_run.h"

namespace mcdpr::cli {

void AddNoPlotsFlag(CLI::App& cmd, bool& no_plots) {
  cmd.add_flag("--no-plots", no_plots,
               "Write no figures and no 3D replay (report.html then has the summary only)");
}

}  // namespace mcdpr::cli
