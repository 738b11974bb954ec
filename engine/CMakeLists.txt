# The engine: headless, no Qt. One static library per module (DESIGN.md).
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(sim)
add_subdirectory(lio)
add_subdirectory(eval)
add_subdirectory(grid)
add_subdirectory(amcl)
add_subdirectory(project)
