# The engine: headless, no Qt. One static library per module (DESIGN.md).
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(sim)
