// The one source of eigenhand_pch (cmake/precompiled_headers.cmake): the
// target exists to compile the library's shared precompiled header, and
// CMake gives a target a precompiled header only if it has a source file.
