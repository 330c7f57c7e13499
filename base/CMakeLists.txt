# dob::base — what every module uses to say "could not run" and "stop now": Status/StatusOr
# (status.h) and the request's Deadline (deadline.h). No dependency of its own.
add_library(dob_base src/status.cc src/deadline.cc)
add_library(dob::base ALIAS dob_base)
target_include_directories(dob_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
