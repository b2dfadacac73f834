# One test executable per library, in the library's own folder.
add_subdirectory(common)
add_subdirectory(dem)
add_subdirectory(specimen)
add_subdirectory(analysis)
add_subdirectory(torsion)
add_subdirectory(gap)
