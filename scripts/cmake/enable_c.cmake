# Included right after the top-level project() (CMAKE_PROJECT_INCLUDE): FindHDF5 try-compiles a C file,
# which needs the C language enabled; harmless if the project already enables it.
enable_language(C)
