# ramus_check_module_links(): fails the configure step when a library links against the
# dependency direction of ../shared/DESIGN.md. Call it at the end of the top-level CMakeLists,
# once every target exists. Links are followed recursively (geometry -> X -> Vulkan counts), so
# a PUBLIC dependency added anywhere below is caught. Include direction is checked by
# tools/check-module-direction.py.

# _ramus_forbid_links(target regex why): every link item reachable from `target` through
# LINK_LIBRARIES and INTERFACE_LINK_LIBRARIES is lower-cased and matched against `regex`;
# each match is appended to `violations` in the caller. A target that does not exist (yet) is
# skipped.
function(_ramus_forbid_links target regex why)
    if(NOT TARGET ${target})
        return()
    endif()
    set(found "")
    set(queue ${target})
    string(MAKE_C_IDENTIFIER "${target}" seen)
    set(chain_${seen} ${target})
    while(queue)
        list(POP_FRONT queue current)
        set(items "")
        foreach(property LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
            get_target_property(value ${current} ${property})
            if(value)
                list(APPEND items ${value})
            endif()
        endforeach()
        foreach(item IN LISTS items)
            # Static libraries carry their private links as $<LINK_ONLY:X>; links made from
            # another directory come wrapped in ::@(directory-id) markers.
            if(item MATCHES "^::@")
                continue()
            endif()
            string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" item "${item}")
            if(item MATCHES "\\$<")
                # Any other generator expression: consider every name in it (over-approximates).
                string(REGEX MATCHALL "[A-Za-z0-9_.+-]+(::[A-Za-z0-9_.+-]+)*" names "${item}")
            else()
                set(names "${item}")
            endif()
            foreach(name IN LISTS names)
                if(TARGET ${name})
                    get_target_property(aliased ${name} ALIASED_TARGET)
                    if(aliased)
                        set(name ${aliased})
                    endif()
                endif()
                string(MAKE_C_IDENTIFIER "${name}" id)
                if(id IN_LIST seen)
                    continue()
                endif()
                list(APPEND seen ${id})
                string(MAKE_C_IDENTIFIER "${current}" current_id)
                set(chain_${id} "${chain_${current_id}} -> ${name}")
                string(TOLOWER "${name}" lower)
                if(lower MATCHES "${regex}")
                    list(APPEND found "${target} links ${name} (${chain_${id}}): ${why}")
                elseif(TARGET ${name})
                    list(APPEND queue ${name})
                endif()
            endforeach()
        endforeach()
    endwhile()
    set(violations ${violations} ${found} PARENT_SCOPE)
endfunction()

function(ramus_check_module_links)
    set(violations "")
    # geometry has no Vulkan: no engine-side Ramus target, nothing named *vulkan* (targets, -l
    # flags, library paths).
    _ramus_forbid_links(ramus_geometry "^ramus_(engine|shaders|passes|frame|app)$|vulkan"
        "ramus::geometry must not link a Vulkan or engine target")
    # The frame library is what the CLI, viewer, tests and Python module share: no CLI code.
    _ramus_forbid_links(ramus_frame "^(ramus_app|cli11::cli11)$"
        "ramus::frame must not link ramus_app or CLI11::CLI11")
    if(violations)
        list(JOIN violations "\n  " text)
        message(FATAL_ERROR "module links against the dependency direction:\n  ${text}")
    endif()
endfunction()
