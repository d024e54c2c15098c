# find_package(OpenImageIO) for the harness.  Debian's OpenImageIO 2.4 config lists /usr/include/opencv4
# among its include dirs even when libopencv-dev is not installed, which makes CMake refuse to generate;
# drop include dirs that do not exist.
find_package(OpenImageIO CONFIG REQUIRED)
foreach(_oiio_target OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
  if(TARGET ${_oiio_target})
    get_target_property(_oiio_dirs ${_oiio_target} INTERFACE_INCLUDE_DIRECTORIES)
    if(_oiio_dirs)
      set(_oiio_kept "")
      foreach(_dir ${_oiio_dirs})
        if(EXISTS "${_dir}")
          list(APPEND _oiio_kept "${_dir}")
        endif()
      endforeach()
      set_target_properties(${_oiio_target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_kept}")
    endif()
  endif()
endforeach()
