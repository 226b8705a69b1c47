# The Python module `clipkit` (docs/PYTHON.md): the pure-Python package in
# python/clipkit/ and its native part clipkit._clipkit (pybind11), over the
# static library and the oracle. In the build tree the package is assembled
# in ${CMAKE_CURRENT_BINARY_DIR} (PYTHONPATH for the tests); `cmake --install`
# puts it into ${CLIPKIT_PYTHON_INSTALL_DIR} under the prefix.
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(clipkit_python MODULE src/module.cpp)
set_target_properties(clipkit_python PROPERTIES
  OUTPUT_NAME _clipkit
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/clipkit)
target_link_libraries(clipkit_python PRIVATE clipkit clipkit_oracle)
clipkit_warnings(clipkit_python)

set(CLIPKIT_PYTHON_SOURCES __init__.py oracle.py strategies.py)
foreach(f ${CLIPKIT_PYTHON_SOURCES})
  configure_file(clipkit/${f} ${CMAKE_CURRENT_BINARY_DIR}/clipkit/${f} COPYONLY)
endforeach()

# <prefix>/lib/python3.N/site-packages: the posix_prefix scheme (Debian's
# default scheme adds local/ and dist-packages, which is for /usr/local).
set(CLIPKIT_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
    CACHE STRING "Where `cmake --install` puts the clipkit package, relative to the prefix")
if(CLIPKIT_INSTALL)
  install(TARGETS clipkit_python LIBRARY DESTINATION ${CLIPKIT_PYTHON_INSTALL_DIR}/clipkit)
  foreach(f ${CLIPKIT_PYTHON_SOURCES})
    install(FILES clipkit/${f} DESTINATION ${CLIPKIT_PYTHON_INSTALL_DIR}/clipkit)
  endforeach()
endif()
