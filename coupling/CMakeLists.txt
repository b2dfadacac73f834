# The DEM-continuum layer, one library per room (docs/architecture.md).
add_subdirectory(analysis)
add_subdirectory(torsion)
add_subdirectory(gap)
add_subdirectory(exchange)
