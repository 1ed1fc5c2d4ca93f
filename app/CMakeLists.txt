# The application layer: commands, reports and output files.
add_library(ankle_app
  json_writer.cpp
  output_files.cpp
  response_table.cpp
  model_source.cpp
  solve_command.cpp
)
target_include_directories(ankle_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ankle_app PUBLIC ankle_model ankle_xml CLI11::CLI11 Threads::Threads)

add_executable(ankle main.cpp)
target_link_libraries(ankle PRIVATE ankle_app)
