add_subdirectory(Cxx)
add_subdirectory(Rendering)
add_subdirectory(GUI)
add_subdirectory(Python)
