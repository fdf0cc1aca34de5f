# ramus_warnings / ramus_sanitizers: INTERFACE targets every Ramus target links.
add_library(ramus_warnings INTERFACE)
target_compile_options(ramus_warnings INTERFACE
    -Wall -Wextra -Wpedantic -Wno-unused-parameter
    # g++ 12.2 miscompiles (double)(float)x round trips under the tree SLP vectorizer
    # (../shared/LAVAPIPE.md): positions are rounded to float for the GPU.
    -fno-tree-slp-vectorize)
if(RAMUS_WERROR)
    target_compile_options(ramus_warnings INTERFACE -Werror)
endif()

add_library(ramus_sanitizers INTERFACE)
if(RAMUS_TSAN)
    target_compile_options(ramus_sanitizers INTERFACE -fsanitize=thread -fno-omit-frame-pointer -g)
    target_link_options(ramus_sanitizers INTERFACE -fsanitize=thread)
elseif(RAMUS_SANITIZE)
    target_compile_options(ramus_sanitizers INTERFACE
        -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(ramus_sanitizers INTERFACE -fsanitize=address,undefined)
endif()

add_library(ramus_common INTERFACE)
target_link_libraries(ramus_common INTERFACE ramus_warnings ramus_sanitizers)
target_include_directories(ramus_common INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:include/ramus>)

# ramus_module_library(name dir): a static library of every .cpp under dir (a module grows file
# by file; an empty module still yields a linkable library).
function(ramus_module_library name dir)
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(NOT sources)
        set(empty ${CMAKE_CURRENT_BINARY_DIR}/${name}_empty.cpp)
        file(CONFIGURE OUTPUT ${empty} CONTENT "// ${name} has no sources yet.\n")
        set(sources ${empty})
    endif()
    add_library(${name} STATIC ${sources})
endfunction()
