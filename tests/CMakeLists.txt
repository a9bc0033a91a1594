# tests
add_subdirectory(plugins)
add_subdirectory(sdk)
add_subdirectory(cli)
add_subdirectory(dataset)
add_subdirectory(e2e)
add_subdirectory(conformance)
add_subdirectory(devices)
