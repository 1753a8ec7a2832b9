# Writes a C++ source defining `const char* const <SYMBOL>` as the text of
# INPUT: cmake -DINPUT=... -DOUTPUT=... -DSYMBOL=taut::render::kViewerTemplate -P embed_text.cmake
file(READ "${INPUT}" text)
set(delim "taut_embed")
string(FIND "${text}" ")${delim}\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw-string delimiter )${delim}\"")
endif()
string(REGEX REPLACE "::[^:]*$" "" ns "${SYMBOL}")
string(REGEX REPLACE "^.*::" "" name "${SYMBOL}")
file(WRITE "${OUTPUT}.tmp"
     "// Generated from ${INPUT} at build time; do not edit.\n"
     "namespace ${ns} {\nextern const char* const ${name};\n"
     "const char* const ${name} = R\"${delim}(${text})${delim}\";\n}\n")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
