// SPDX-License-Identifier: BSD-3-Clause
#include "mcdpr/io/motion_csv.h"

#include <filesystem>
#include <iomanip>
#include <sstream>

#include "mcdpr/io/atomic_file.h"

namespace mcdpr::io {
namespace {

// Writes rows of one command file: header() once, then row(k) per sample.
template <class Header, class Row>
std::string Csv(const MotionPlan& m, Header&& header, Row&& row) {
  std::ostringstream s;
  s << std::setprecision(10);
  s << "t_s";
  header(s);
  s << "\n";
  for (std::size_t k = 0; k < m.samples.size(); ++k) {
    s << m.samples[k].t;
    row(s, k);
    s << "\n";
  }
  return s.str();
}

}  // namespace

std::string TrajectoryCsv(const MotionPlan& m) {
  const int p = m.scenario.robot.num_bases();
  return Csv(
      m,
      [&](std::ostream& s) {
        s << ",px_m,py_m,pz_m,vx_m_s,vy_m_s,vz_m_s";
        for (const BaseSpec& b : m.scenario.robot.bases) {
          s << "," << b.name << "_x_m," << b.name << "_y_m," << b.name << "_heading_rad," << b.name
            << "_speed_m_s," << b.name << "_yaw_rate_rad_s," << b.name << "_tracking_error_m";
        }
      },
      [&](std::ostream& s, std::size_t k) {
        const MotionSample& x = m.samples[k];
        for (int c = 0; c < 3; ++c) s << "," << x.x[c];
        for (int c = 0; c < 3; ++c) s << "," << x.v[c];
        for (int j = 0; j < p; ++j) {
          const BaseCommand& b = m.commands[k].bases[j];
          const Eigen::Vector2d planned = Config::BaseOf(x.x, j);
          s << "," << planned.x() << "," << planned.y() << "," << b.heading << "," << b.speed << ","
            << b.yaw_rate << "," << (b.position - planned).norm();
        }
      });
}

std::string WheelsCsv(const MotionPlan& m) {
  return Csv(
      m,
      [&](std::ostream& s) {
        for (const BaseSpec& b : m.scenario.robot.bases) {
          s << "," << b.name << "_left_rad_s," << b.name << "_right_rad_s," << b.name
            << "_saturated";
        }
      },
      [&](std::ostream& s, std::size_t k) {
        for (const BaseCommand& b : m.commands[k].bases) {
          s << "," << b.wheel_left << "," << b.wheel_right << "," << (b.saturated ? 1 : 0);
        }
      });
}

std::string CablesCsv(const MotionPlan& m) {
  const int p = m.scenario.robot.num_bases();
  return Csv(
      m,
      [&](std::ostream& s) {
        for (int j = 1; j <= p; ++j) {
          s << ",cable" << j << "_length_m,cable" << j << "_rate_m_s,cable" << j
            << "_drum_angle_rad,cable" << j << "_drum_speed_rad_s,cable" << j << "_tension_N";
        }
        s << ",capacity_margin_N";
      },
      [&](std::ostream& s, std::size_t k) {
        const CommandSample& c = m.commands[k];
        for (int j = 0; j < p; ++j) {
          const CableCommand& cable = c.cables[j];
          s << "," << cable.length << "," << cable.rate << "," << cable.drum_angle << ","
            << cable.drum_speed << ",";
          if (c.tensions.size()) s << c.tensions[j];
        }
        s << "," << c.capacity_margin;
      });
}

void WriteMotionFiles(const std::string& dir, const MotionPlan& motion) {
  const std::filesystem::path d(dir);
  WriteFileAtomically((d / kMotionFiles[0]).string(), TrajectoryCsv(motion));
  WriteFileAtomically((d / kMotionFiles[1]).string(), WheelsCsv(motion));
  WriteFileAtomically((d / kMotionFiles[2]).string(), CablesCsv(motion));
}

}  // namespace mcdpr::io
