# The ANTLR-generated lexer and parser, checked in (scripts/regenerate-parser).
file(SHA256 ${CMAKE_CURRENT_SOURCE_DIR}/Belt.g4 grammar_hash)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/generated/Belt.g4.sha256 generated_hash)
string(STRIP "${generated_hash}" generated_hash)
if(NOT grammar_hash STREQUAL generated_hash)
  message(FATAL_ERROR "grammar/Belt.g4 changed since grammar/generated/ was made: run scripts/regenerate-parser")
endif()

add_library(beltc_grammar STATIC
  generated/BeltLexer.cpp
  generated/BeltParser.cpp)
target_include_directories(beltc_grammar SYSTEM PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/generated)
target_include_directories(beltc_grammar SYSTEM PUBLIC ${ANTLR4_INCLUDE_DIR})
target_link_libraries(beltc_grammar PUBLIC antlr4_shared)
# ANTLR's generated C++ uses u8 literals that become char8_t in C++20.
target_compile_options(beltc_grammar PRIVATE -fno-char8_t -w)
# Clang rejects one header of ANTLR 4.9's runtime (misc/InterpreterDataReader.h
# default-constructs a Vocabulary whose const members have no initialiser;
# GCC lets it pass), which beltc does not use: for clang (the fuzzer), the
# runtime's umbrella header without it comes first.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  file(READ ${ANTLR4_INCLUDE_DIR}/antlr4-runtime.h umbrella)
  string(REPLACE "#include \"misc/InterpreterDataReader.h\"" "" umbrella "${umbrella}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/clang/antlr4-runtime.h "${umbrella}")
  target_include_directories(beltc_grammar SYSTEM BEFORE PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/clang)
endif()
