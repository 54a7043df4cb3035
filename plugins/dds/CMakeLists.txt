message(STATUS "pamor: plugin 'dds' not built yet")
