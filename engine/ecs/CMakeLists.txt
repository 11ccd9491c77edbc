# engine_ecs: entities, sparse-set component storages, the registry and views.
add_library(engine_ecs STATIC
  entity.cpp
  registry.cpp
  sparse_set.cpp
  type_id.cpp
)
target_link_libraries(engine_ecs
  PUBLIC engine_core
)
