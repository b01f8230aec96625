// Reads configuration lists: CSV rows `px,py,pz,b1x,b1y,...,bpx,bpy` (F0, m), an optional header.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace mcdpr::io {

// Throws ScenarioError (`FILE:LINE: ...`) on a row with the wrong column count or a bad number.
std::vector<Eigen::VectorXd> ReadConfigurationsCsv(const std::string& path, int num_bases);

}  // namespace mcdpr::io
