// Fixture for tests/check_module_includes.cmake: aam uses io; this is allowed.
#include "dv/io/good.h"
#include "modeldata.h"
