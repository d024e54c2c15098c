# Binary drop-ins for Mesa's libraries (option MYGL_DROPIN), built from mygl's objects into
# ${CMAKE_BINARY_DIR}/dropin/:
#
#   libOSMesa.so.8  soname libOSMesa.so.8, exports gl* and OSMesa* (mygl's objects without glu/)
#   libGLU.so.1     soname libGLU.so.1, exports glu*; built from mygl's glu/ objects only and linked
#                   against the drop-in libOSMesa.so.8, so its gl* calls go through the public entry
#                   points of that one library (GLU carries no copy of GL; it records into display lists
#                   like any client).
#
# A program linked against Mesa (-lOSMesa -lGLU) runs on mygl, without a rebuild, with
# LD_LIBRARY_PATH=<build>/dropin.  Mesa exports these names unversioned, so unversioned exports match.
set(MYGL_DROPIN_DIR ${CMAKE_BINARY_DIR}/dropin)
find_package(Threads REQUIRED)

# The object files of mygl_objects split by folder: glu/ into libGLU, everything else into libOSMesa.
set(_mygl_objs $<TARGET_OBJECTS:mygl_objects>)
set(_mygl_glu_regex "/src/glu/")

add_library(mygl_dropin_osmesa SHARED $<FILTER:${_mygl_objs},EXCLUDE,${_mygl_glu_regex}>)
set_target_properties(mygl_dropin_osmesa PROPERTIES
  OUTPUT_NAME OSMesa VERSION 8.0.0 SOVERSION 8 LINKER_LANGUAGE C
  LIBRARY_OUTPUT_DIRECTORY ${MYGL_DROPIN_DIR})
target_link_libraries(mygl_dropin_osmesa PRIVATE Threads::Threads m)
target_link_options(mygl_dropin_osmesa PRIVATE -Wl,--no-undefined)
add_dependencies(mygl_dropin_osmesa mygl_objects)

add_library(mygl_dropin_glu SHARED $<FILTER:${_mygl_objs},INCLUDE,${_mygl_glu_regex}>)
set_target_properties(mygl_dropin_glu PROPERTIES
  OUTPUT_NAME GLU VERSION 1.3.1 SOVERSION 1 LINKER_LANGUAGE C
  LIBRARY_OUTPUT_DIRECTORY ${MYGL_DROPIN_DIR}
  # Found beside itself at run time even without LD_LIBRARY_PATH.
  BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN")
target_link_libraries(mygl_dropin_glu PRIVATE mygl_dropin_osmesa m)
target_link_options(mygl_dropin_glu PRIVATE -Wl,--no-undefined)
add_dependencies(mygl_dropin_glu mygl_objects)

add_custom_target(mygl_dropin ALL DEPENDS mygl_dropin_osmesa mygl_dropin_glu)

# Installed into <libdir>/mygl-dropin/, never into <libdir> itself: they must not shadow Mesa system-wide.
install(TARGETS mygl_dropin_osmesa mygl_dropin_glu
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/mygl-dropin COMPONENT dropin)
