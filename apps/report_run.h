// SPDX-License-Identifier: BSD-3-Clause
// The CLI's side of the report pages: the --no-plots flag; the pieces themselves are the
// report library's (mcdpr/report/plan_folder.h).
#pragma once

#include <CLI/CLI.hpp>

#include "mcdpr/report/plan_folder.h"

namespace mcdpr::cli {

using report::DrawPlanFigures;
using report::FigureFiles;
using report::FigureOf;
using report::kCompareFigures;
using report::kPlanFigures;
using report::kReportFile;
using report::kSimulationFigures;
using report::Number;
using report::PlanNotes;
using report::PlanSummaryRows;
using report::PlotsAvailable;
using report::ReplayScene;
using report::SummaryRows;
using report::WriteReport;

void AddNoPlotsFlag(CLI::App& cmd, bool& no_plots);

}  // namespace mcdpr::cli
