// The translation unit that builds the tests' shared precompiled header (tests/CMakeLists.txt,
// flypath_test_pch); every test executable reuses it. It defines nothing.
