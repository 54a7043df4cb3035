# Debian 12's libxsimd-dev 8.1 exports a target that links a library named `xtl`, which Debian
# does not ship; linking then fails with "cannot find -lxtl". xsimd needs nothing from xtl, so an
# empty interface target of that name satisfies it. Harmless where a real xtl exists.
if(NOT TARGET xtl)
  add_library(xtl INTERFACE IMPORTED)
endif()
find_package(xsimd 8 REQUIRED)
