// package://NAME/REST mesh paths, resolved as ROS does: each folder of the
// search path either is package NAME itself or holds it, as a subfolder
// named NAME or as any subfolder whose package.xml says <name>NAME</name>.
#pragma once

#include <string>
#include <vector>

namespace eigenhand::model {

// The search path: `given` (--package-path, in order) then the entries of
// ROS_PACKAGE_PATH (colon-separated; `ros_package_path` is its value, null
// if unset). Empty entries are dropped.
std::vector<std::string> package_search_path(const std::vector<std::string>& given, const char* ros_package_path);

// Whether `uri` starts with package://.
bool is_package_uri(const std::string& uri);

// The file `uri` (package://NAME/REST) names. For each folder D in order:
// D itself if its package.xml names NAME (without one: if D is named NAME),
// else D/NAME,
// else a direct subfolder of D whose package.xml names NAME; the first found
// wins and REST is taken inside it. Throws std::invalid_argument naming the
// URI, the folders searched and the fix when none holds the package.
std::string resolve_package_uri(const std::string& uri, const std::vector<std::string>& search_path);

}  // namespace eigenhand::model
