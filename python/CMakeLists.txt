# The Python module: a package `spectrad` (python/spectrad/__init__.py) around the compiled
# core spectrad._core (pybind11). Built into ${CMAKE_BINARY_DIR}/spectrad, so
# `cd build && python3 -c "import spectrad"` (or PYTHONPATH=build) works without installing;
# `cmake --install` puts it in SPECTRAD_PYTHON_INSTALL_DIR.
set(_pkg ${CMAKE_BINARY_DIR}/spectrad)
pybind11_add_module(spectrad_python MODULE NO_EXTRAS
  src/module.cpp src/bind_spectrum.cpp src/bind_colour.cpp src/bind_radiometry.cpp src/bind_brdf.cpp
  src/bind_render.cpp src/bind_jobs.cpp)
target_link_libraries(spectrad_python PRIVATE spectrad::spectrad spectrad::warnings)
# GCC 12 reports pybind11's numpy.h (array_t::mutable_data's PyArray_Check) as a potential null
# dereference at -O2: pybind11 checks the pointer itself; the warning is about its header.
# (Per source: source options follow the warnings target's -Wnull-dereference on the command line.)
get_target_property(_py_sources spectrad_python SOURCES)
set_source_files_properties(${_py_sources} PROPERTIES COMPILE_OPTIONS $<$<CXX_COMPILER_ID:GNU>:-Wno-null-dereference>)
set_target_properties(spectrad_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${_pkg})
foreach(f __init__.py)
  configure_file(spectrad/${f} ${_pkg}/${f} COPYONLY)
endforeach()

set(SPECTRAD_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages" CACHE PATH
    "Where cmake --install puts the spectrad package (relative: under the prefix)")
# (Debian's python3 reads /usr/local/lib/python3.X/dist-packages for the default prefix.)
install(TARGETS spectrad_python LIBRARY DESTINATION ${SPECTRAD_PYTHON_INSTALL_DIR}/spectrad)
install(FILES spectrad/__init__.py DESTINATION ${SPECTRAD_PYTHON_INSTALL_DIR}/spectrad)
