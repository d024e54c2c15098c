# Developer tools: each in a folder of its own.
add_subdirectory(compare)
