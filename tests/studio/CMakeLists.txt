# Tests of dvtool and dvstudio as programs (filled in below)
