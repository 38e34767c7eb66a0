# python/: the Python module `auvsim` — the C++ extension `_auvsim` (pybind11) over engine/,
# control/, render/ and app/, and the pure-Python package around it (auvsim/*.py). Both land in
# ${PROJECT_BINARY_DIR}/python/auvsim, so `PYTHONPATH=build/python` makes `import auvsim` work.

# Debian's python3-numpy and python3-pytest are installed for the system interpreter; prefer it
# over a python3 found first on PATH (pyenv shims, venvs without numpy).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(AUVSIM_PYTHON_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "")
set(AUVSIM_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "")

file(GLOB python_sources CONFIGURE_DEPENDS src/*.cc)
pybind11_add_module(_auvsim ${python_sources})
target_link_libraries(_auvsim PRIVATE auvsim_app)
target_include_directories(_auvsim PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(_auvsim PRIVATE AUVSIM_VERSION="${PROJECT_VERSION}")
set_target_properties(_auvsim PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${AUVSIM_PYTHON_DIR}/auvsim
  CXX_VISIBILITY_PRESET hidden)

# The pure-Python part, copied beside the extension (re-copied whenever a file changes).
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/auvsim/*.py)
foreach(file IN LISTS package_files)
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${AUVSIM_PYTHON_DIR}/auvsim/${name} COPYONLY)
endforeach()
configure_file(auvsim/_paths.py.in ${AUVSIM_PYTHON_DIR}/auvsim/_paths.py @ONLY)
