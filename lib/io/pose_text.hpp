// A rigid pose as one line of text, "x,y,z,qw,qx,qy,qz" (metres; the unit
// quaternion with qw >= 0, so one rotation always reads the same), every
// number in io::format_round_trip form: the object poses of candidate and
// validation CSVs.
#pragma once

#include <Eigen/Geometry>
#include <string>

namespace eigenhand::io {

std::string pose_text(const Eigen::Isometry3d& pose);

}  // namespace eigenhand::io
