# The Python module `ramus` (python/ramus_module.cpp; ../shared/DESIGN.md, Library), built when
# pybind11 (Debian's pybind11-dev) is found, next to its type stubs in build/python/. Debian's
# python3 (which has numpy) is preferred over a pyenv or venv one.
if(EXISTS /usr/bin/python3 AND NOT DEFINED Python_EXECUTABLE)
    set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python_Development.Module_FOUND)
    message(STATUS "ramus: pybind11 or the Python headers not found: no Python module")
    return()
endif()
pybind11_add_module(ramus_python MODULE ramus_module.cpp)
set_target_properties(ramus_python PROPERTIES OUTPUT_NAME ramus
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(ramus_python PRIVATE ramus::geometry ramus::frame)
configure_file(ramus.pyi ${CMAKE_BINARY_DIR}/python/ramus.pyi COPYONLY)
set(RAMUS_PYTHON_MODULE_DIR ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
set(RAMUS_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)
