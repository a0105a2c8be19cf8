// The one source of the GUI tests' precompiled-header target
// (tests/ui/CMakeLists.txt): the header is built with it and reused by each test.
