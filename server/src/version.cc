#include "server/version.h"

#include "dob_version_config.h"  // generated: DOB_VERSION_STRING (cmake/DobVersion.cmake)

namespace dob {

std::string_view DobVersion() { return DOB_VERSION_STRING; }

}  // namespace dob
