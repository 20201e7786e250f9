# The Python package `pushcert` (docs/python.md): the extension module _pushcert (one
# translation unit over the project's libraries and the independent checker) and the
# pure-Python files beside it, assembled in build/python/pushcert/ so that
# PYTHONPATH=build/python imports it; `cmake --install` puts the package in the
# interpreter's site directory.
#
# The folder, sources and links of the module, also read by tests/layout when the
# module is not built (PUSHCERT_PYTHON=OFF).
set(PUSHCERT_PYTHON_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "")
set(PUSHCERT_PYTHON_SOURCES binding.cpp CACHE INTERNAL "")
set(PUSHCERT_PYTHON_LINKS pushcert_reports pushcert_checker CACHE INTERNAL "")
set(package_files __init__.py _errors.py _exact.py plot.py library.py _pushcert.pyi py.typed)
if(NOT PUSHCERT_PYTHON)
  return()
endif()

# Debian's interpreter, which has the packages the package and its tests use (numpy,
# matplotlib, pytest), unless another one is named with -DPython3_EXECUTABLE.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python interpreter the package is built for")
endif()
find_package(Python3 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(package_dir ${PROJECT_BINARY_DIR}/python/pushcert)
# NO_EXTRAS: no link-time optimisation, which on one translation unit beside static
# libraries compiled without it only costs link time (the module took 25 s with it, 22 s
# without, on this 2-core machine).
pybind11_add_module(pushcert_python MODULE NO_EXTRAS binding.cpp)
set_target_properties(pushcert_python PROPERTIES OUTPUT_NAME _pushcert LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_link_libraries(pushcert_python PRIVATE pushcert_reports pushcert_checker)

# The pure-Python files, copied whenever they change.
set(copied "")
foreach(file IN LISTS package_files)
  add_custom_command(OUTPUT ${package_dir}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/pushcert/${file} ${package_dir}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pushcert/${file})
  list(APPEND copied ${package_dir}/${file})
endforeach()
add_custom_target(pushcert_python_files ALL DEPENDS ${copied})
add_dependencies(pushcert_python pushcert_python_files)

# The site directory below the install prefix: lib/pythonX.Y/site-packages, or
# dist-packages for Debian's interpreter (whose default prefix /usr/local has
# lib/pythonX.Y/dist-packages on its path).
execute_process(COMMAND ${Python3_EXECUTABLE} -c
  "import sysconfig; d = sysconfig.get_path('platlib', 'posix_prefix', vars={'platbase': '', 'base': ''}).lstrip('/'); print(d.replace('site-packages', 'dist-packages') if sysconfig.get_default_scheme() == 'posix_local' else d)"
  OUTPUT_VARIABLE site_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
set(PUSHCERT_PYTHON_INSTALL_DIR ${site_dir} CACHE STRING
  "where cmake --install puts the Python package, relative to the prefix (or absolute)")
install(TARGETS pushcert_python LIBRARY DESTINATION ${PUSHCERT_PYTHON_INSTALL_DIR}/pushcert)
list(TRANSFORM package_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/pushcert/)
install(FILES ${package_files} DESTINATION ${PUSHCERT_PYTHON_INSTALL_DIR}/pushcert)
