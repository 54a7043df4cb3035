message(STATUS "pamor: plugin 'lcm' not built yet")
