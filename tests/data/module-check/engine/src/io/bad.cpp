// Fixture for tests/check_module_includes.cmake: io may not see aam, nor aam's internals.
#include "dv/io/good.h"
#include "dv/aam/aammodel.h"
#include "aam/modeldata.h"
