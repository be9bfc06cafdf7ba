# Example external localizer (docs/external-protocol.md): hallway's csm behind the line
# protocol of --external, tested end to end by tests/harness/test_external.cpp.
add_executable(external_csm external_csm.cpp)
target_link_libraries(external_csm PRIVATE hallway::harness)
hallway_warnings(external_csm)
