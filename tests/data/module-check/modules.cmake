set(MODULES "core;io;aam")
set(USES_core "")
set(USES_io "core")
set(USES_aam "core;io")
