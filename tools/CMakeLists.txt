# Developer tools: each in a folder of its own.
add_subdirectory(compare)
add_subdirectory(rotate)
add_subdirectory(render)
