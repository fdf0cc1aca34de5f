# cmake -DIN=file -DOUT=file.cpp -DVAR=name -P RamusEmbedFile.cmake: one file as a byte array.
file(READ ${IN} hex HEX)
string(LENGTH "${hex}" length)
math(EXPR size "${length} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
file(WRITE ${OUT} "// Generated from ${IN}.\n#include <cstddef>\nextern const unsigned char ${VAR}[];\nextern const std::size_t ${VAR}_size;\nconst unsigned char ${VAR}[] = {${bytes}};\nconst std::size_t ${VAR}_size = ${size};\n")
