# One test executable per module folder and kind:
#   tests/<module>/*_test.cpp     -> ramus_<module>_tests     (label "unit"; also run under sanitizers)
#   tests/<module>/*_vk_test.cpp  -> ramus_<module>_vk_tests  (label "vulkan"; lavapipe + validation)
# Tests that read ../shared/data skip with a message when it is absent.
include(GoogleTest)

file(GLOB_RECURSE RAMUS_TEST_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(ramus_test_support STATIC ${RAMUS_TEST_SUPPORT_SOURCES}
    ${CMAKE_CURRENT_SOURCE_DIR}/support/shared_data.h)
target_link_libraries(ramus_test_support PUBLIC ramus_common GTest::gtest)
target_compile_definitions(ramus_test_support PUBLIC
    RAMUS_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    RAMUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RAMUS_BINARY_DIR="${PROJECT_BINARY_DIR}")

function(ramus_add_test_executable module kind label)
    if(kind STREQUAL "vk")
        file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_vk_test.cpp)
        set(name ramus_${module}_vk_tests)
    else()
        file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
        list(FILTER sources EXCLUDE REGEX "_vk_test\\.cpp$")
        set(name ramus_${module}_tests)
    endif()
    if(NOT RAMUS_BUILD_VIEWER)
        list(FILTER sources EXCLUDE REGEX "/tools/view[^/]*_test\\.cpp$")
    endif()
    if(NOT sources)
        return()
    endif()
    add_executable(${name} ${sources})
    target_link_libraries(${name} PRIVATE ramus_test_support GTest::gtest_main ${ARGN})
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
        PROPERTIES LABELS ${label} TIMEOUT 900
        WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
endfunction()

ramus_add_test_executable(geometry unit unit ramus::geometry)
ramus_add_test_executable(engine unit unit ramus::engine)
ramus_add_test_executable(engine vk vulkan ramus::engine)
ramus_add_test_executable(passes vk vulkan ramus::passes)
ramus_add_test_executable(frame unit unit ramus::frame)
ramus_add_test_executable(frame vk vulkan ramus::frame)
ramus_add_test_executable(tools unit unit ramus_app)
ramus_add_test_executable(tools vk vulkan ramus_app)

# Module direction (tools/check-module-direction.py) and the checker's own test.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME module_direction
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check-module-direction.py)
add_test(NAME check_module_direction_test
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/check_module_direction_test.py)
set_tests_properties(module_direction check_module_direction_test PROPERTIES LABELS unit)

# Real clients (meshio, VTK, OpenCV) read the outputs: Debian's python3 has their packages (a
# python3 of pyenv or a venv may not), so prefer it; the test skips where a client is absent.
if(EXISTS /usr/bin/python3)
    set(RAMUS_CLIENT_PYTHON /usr/bin/python3 CACHE FILEPATH "python3 with numpy, meshio, vtk, cv2")
else()
    set(RAMUS_CLIENT_PYTHON ${Python3_EXECUTABLE} CACHE FILEPATH "python3 with numpy, meshio, vtk, cv2")
endif()
add_test(NAME real_clients
    COMMAND ${RAMUS_CLIENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/real_clients_test.py
            $<TARGET_FILE:ramus>)
set_tests_properties(real_clients PROPERTIES LABELS vulkan SKIP_RETURN_CODE 77 TIMEOUT 300)
# The Khronos glTF-Validator (npm, installed by tools/install-deps.sh under .clients/).
find_program(RAMUS_NODE node)
if(RAMUS_NODE)
    add_test(NAME gltf_validator
        COMMAND ${RAMUS_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/gltf_validator_test.js
                $<TARGET_FILE:ramus>)
    set_tests_properties(gltf_validator PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 120
        ENVIRONMENT "NODE_PATH=${PROJECT_SOURCE_DIR}/.clients/node_modules")
endif()

# The Python module (python/): pytest over tests/python, against the built module and binary.
if(TARGET ramus_python)
    add_test(NAME python_module
        COMMAND ${RAMUS_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/run_pytest.py
                ${CMAKE_CURRENT_SOURCE_DIR}/python)
    # Serial: one test times two threads against one after the other.
    set_tests_properties(python_module PROPERTIES LABELS vulkan SKIP_RETURN_CODE 77 TIMEOUT 600
        RUN_SERIAL TRUE
        ENVIRONMENT "PYTHONPATH=${RAMUS_PYTHON_MODULE_DIR};RAMUS_BINARY=$<TARGET_FILE:ramus>")
endif()

# An embedding program: links only ramus::geometry and ramus::frame (the library API).
add_executable(ramus_frame_consumer consumer/frame_consumer.cpp)
target_link_libraries(ramus_frame_consumer PRIVATE ramus::geometry ramus::frame)
add_test(NAME frame_consumer COMMAND ramus_frame_consumer)
set_tests_properties(frame_consumer PROPERTIES LABELS vulkan SKIP_RETURN_CODE 77 TIMEOUT 300)
