// Fixture for tests/check_module_includes.cmake: a public header that pulls in Eigen.
#include "dv/core/error.h"
#include <Eigen/Dense>
