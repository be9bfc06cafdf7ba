# hallway_docs: docs/yaml-reference.md and the JSON Schemas, printed from the key table.
add_executable(hallway_docs gen_docs.cpp key_markdown.cpp key_schema.cpp)
target_link_libraries(hallway_docs PRIVATE hallway::harness)
hallway_warnings(hallway_docs)

# The example external localizer (docs/external-protocol.md).
add_subdirectory(examples)
