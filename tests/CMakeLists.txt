add_subdirectory(benchmarks)
# ankle_test(NAME SOURCE... LIBS LIBRARY...): a test links only the libraries it tests (and
# what they link), so that it also checks that they link on their own.
function(ankle_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LIBS")
  if(NOT arg_LIBS)
    message(FATAL_ERROR "ankle_test(${name}): name the libraries it tests (LIBS ankle_...)")
  endif()
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # "support/..."
  target_compile_definitions(${name} PRIVATE ANKLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
endfunction()
ankle_test(test_model_reader test_model_reader.cpp LIBS ankle_xml)
ankle_test(test_model_reader_errors test_model_reader_errors.cpp LIBS ankle_xml)
ankle_test(test_model_writer test_model_writer.cpp LIBS ankle_xml)
ankle_test(test_force_laws test_force_laws.cpp LIBS ankle_model)
ankle_test(test_multibody test_multibody.cpp LIBS ankle_model ankle_xml)
ankle_test(test_tree_rest test_tree_rest.cpp LIBS ankle_model ankle_xml)
ankle_test(test_response_derivatives test_response_derivatives.cpp LIBS ankle_model ankle_xml)
ankle_test(test_tree_zone test_tree_zone.cpp LIBS ankle_model ankle_xml)
ankle_test(test_exponential_law test_exponential_law.cpp LIBS ankle_description)
ankle_test(test_blankevoort_law test_blankevoort_law.cpp LIBS ankle_description)
ankle_test(test_blankevoort_model test_blankevoort_model.cpp LIBS ankle_model ankle_xml)
ankle_test(test_format_docs test_format_docs.cpp LIBS ankle_commands)
ankle_test(test_parameter_spec test_parameter_spec.cpp LIBS ankle_description)
ankle_test(test_joint_forces test_joint_forces.cpp LIBS ankle_model ankle_xml)
ankle_test(test_small_linear_algebra test_small_linear_algebra.cpp LIBS ankle_model)
ankle_test(test_statics test_statics.cpp LIBS ankle_model ankle_xml)
ankle_test(test_ipopt_application test_ipopt_application.cpp LIBS ankle_model)
ankle_test(test_neutral_zone test_neutral_zone.cpp LIBS ankle_model ankle_xml)
ankle_test(test_zone_coordinates test_zone_coordinates.cpp LIBS ankle_model)
ankle_test(test_unloaded_pose test_unloaded_pose.cpp LIBS ankle_model ankle_xml)
ankle_test(test_distance_derivatives test_distance_derivatives.cpp LIBS ankle_model)
ankle_test(test_zone_barrier test_zone_barrier.cpp LIBS ankle_model ankle_xml)
ankle_test(test_rest_strain test_rest_strain.cpp LIBS ankle_model ankle_xml)
ankle_test(test_tree_rest_strain test_tree_rest_strain.cpp LIBS ankle_model ankle_xml)
ankle_test(test_calibration test_calibration.cpp LIBS ankle_model ankle_xml)
ankle_test(test_calibration_curve_model test_calibration_curve_model.cpp LIBS ankle_model ankle_xml)
ankle_test(test_calibration_tree test_calibration_tree.cpp LIBS ankle_model ankle_xml)
ankle_test(test_calibration_parameters test_calibration_parameters.cpp LIBS ankle_model ankle_xml)
ankle_test(test_calibration_statistics test_calibration_statistics.cpp LIBS ankle_model ankle_xml)
ankle_test(test_calibration_noise test_calibration_noise.cpp LIBS ankle_model ankle_xml)
ankle_test(test_ipopt_dense_nlp test_ipopt_dense_nlp.cpp LIBS ankle_model)
ankle_test(test_csv_records test_csv_records.cpp LIBS ankle_commands)
ankle_test(test_curve_csv test_curve_csv.cpp LIBS ankle_commands)
ankle_test(test_response_table test_response_table.cpp LIBS ankle_commands)
ankle_test(test_response_columns test_response_columns.cpp LIBS ankle_commands)
ankle_test(test_plausibility test_plausibility.cpp LIBS ankle_model ankle_xml)
ankle_test(test_study_report test_study_report.cpp LIBS ankle_report)
ankle_test(test_figure_writer test_figure_writer.cpp LIBS ankle_report)
ankle_test(test_sensitivity_section test_sensitivity_section.cpp LIBS ankle_report)
ankle_test(test_fan_statistics test_fan_statistics.cpp LIBS ankle_report)
# The prestrain study.
ankle_test(test_study_generation test_study_generation.cpp LIBS ankle_study)
ankle_test(test_error_metric test_error_metric.cpp LIBS ankle_study)
ankle_test(test_study_reader test_study_reader.cpp LIBS ankle_xml)
ankle_test(test_study_run test_study_run.cpp LIBS ankle_study)
# Approaches declared in the study: the registry, and each kind its own test.
ankle_test(test_study_approaches test_study_approaches.cpp LIBS ankle_report)
ankle_test(test_slack_factor_approach approaches/test_slack_factor_approach.cpp LIBS ankle_description)
ankle_test(test_reference_strain_approach approaches/test_reference_strain_approach.cpp LIBS ankle_description)
ankle_test(test_random_approach approaches/test_random_approach.cpp LIBS ankle_description)
ankle_test(test_rest_strain_approach approaches/test_rest_strain_approach.cpp LIBS ankle_description)
ankle_test(test_study_rest_strain test_study_rest_strain.cpp LIBS ankle_study)
ankle_test(test_calibrated_approach approaches/test_calibrated_approach.cpp LIBS ankle_description)
ankle_test(test_study_calibrated test_study_calibrated.cpp LIBS ankle_report)
# Bad input and solver failures through the command line: python3 scripts that
# run the built program on tests/invalid/ and on a model that cannot be solved.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME cli_invalid_inputs
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_invalid_inputs.py --ankle $<TARGET_FILE:ankle>
                   --corpus ${CMAKE_CURRENT_SOURCE_DIR}/invalid --model ${PROJECT_SOURCE_DIR}/xml/planar_ankle.xml)
  add_test(NAME cli_solver_failures
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_solver_failures.py --ankle $<TARGET_FILE:ankle>
                   --model ${PROJECT_SOURCE_DIR}/xml/planar_ankle.xml)
  add_test(NAME cli_study_interrupt
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_study_interrupt.py --ankle $<TARGET_FILE:ankle>)
  add_test(NAME cli_tree_rest_strain
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_tree_rest_strain.py --ankle $<TARGET_FILE:ankle>
                   --model ${PROJECT_SOURCE_DIR}/xml/ankle_subtalar.xml)
  set_tests_properties(cli_invalid_inputs cli_solver_failures cli_study_interrupt PROPERTIES TIMEOUT 600)
  # The statistics, --precision and the sensitivity analysis through the command line.
  add_test(NAME cli_statistics
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_statistics.py --ankle $<TARGET_FILE:ankle>)
  set_tests_properties(cli_statistics PROPERTIES TIMEOUT 600)
  add_test(NAME cli_calibrate
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_calibrate.py --ankle $<TARGET_FILE:ankle>
                   --model ${PROJECT_SOURCE_DIR}/xml/planar_ankle.xml)
  set_tests_properties(cli_calibrate PROPERTIES TIMEOUT 600)
  add_test(NAME cli_calibrate_tree
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_calibrate_tree.py --ankle $<TARGET_FILE:ankle>
                   --model ${PROJECT_SOURCE_DIR}/xml/knee_lachman.xml)
  set_tests_properties(cli_calibrate_tree PROPERTIES TIMEOUT 600)
  # Nothing lost, nothing misread: refused resumes, outputs over inputs, a full disk (a tmpfs
  # it mounts as root; skipped, 77, where it cannot), studies known by content.
  add_test(NAME cli_data_safety
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_data_safety.py --ankle $<TARGET_FILE:ankle>
                   --model ${PROJECT_SOURCE_DIR}/xml/planar_ankle.xml
                   --other-study ${CMAKE_CURRENT_SOURCE_DIR}/data/study_one_approach.xml)
  set_tests_properties(cli_data_safety PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
  # cluster/slurm/ on a one-node Slurm it starts and stops itself (root, ./install-deps.sh --test);
  # skipped (77) without them outside CI. Its own deadline (240 s) comes before the timeout.
  add_test(NAME cluster_slurm
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cluster_slurm.py --ankle $<TARGET_FILE:ankle>
                   --source ${PROJECT_SOURCE_DIR})
  set_tests_properties(cluster_slurm PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
  # `ankle solve --figure`: model.png whole, on two-body and tree models; nothing written when refused.
  add_test(NAME cli_model_figure
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_model_figure.py --ankle $<TARGET_FILE:ankle>
                   --source ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli_model_figure PROPERTIES TIMEOUT 600)
  # --version, a mistyped command, plausibility warnings, the report's Summary.
  add_test(NAME cli_rough_edges
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_rough_edges.py --ankle $<TARGET_FILE:ankle>
                   --model ${PROJECT_SOURCE_DIR}/xml/planar_ankle.xml)
  set_tests_properties(cli_rough_edges PROPERTIES TIMEOUT 600)
else()
  message(WARNING "python3 not found: the command-line tests (cli_invalid_inputs, cli_solver_failures, cli_study_interrupt) are not run")
endif()
ankle_test(test_free_joint test_free_joint.cpp LIBS ankle_commands)
ankle_test(test_free_joint_derivatives test_free_joint_derivatives.cpp LIBS ankle_model ankle_xml)
ankle_test(test_xml_input test_xml_input.cpp LIBS ankle_xml)
# Each unit of the description and the study's bookkeeping on its own.
ankle_test(test_validate test_validate.cpp LIBS ankle_xml)
ankle_test(test_study_plan test_study_plan.cpp LIBS ankle_study)
ankle_test(test_study_manifest test_study_manifest.cpp LIBS ankle_study)
ankle_test(test_study_summary test_study_summary.cpp LIBS ankle_study)
ankle_test(test_candidate_file test_candidate_file.cpp LIBS ankle_study)
ankle_test(test_candidate_record_json test_candidate_record_json.cpp LIBS ankle_study)
ankle_test(test_tree_study test_tree_study.cpp LIBS ankle_study ankle_xml)
ankle_test(test_tree_study_calibrated test_tree_study_calibrated.cpp LIBS ankle_study ankle_xml)
# The statistics: one concept a file in app/stats/, each tested here.
ankle_test(test_bootstrap test_bootstrap.cpp LIBS ankle_stats)
ankle_test(test_quantile test_quantile.cpp LIBS ankle_stats)
ankle_test(test_wilcoxon test_wilcoxon.cpp LIBS ankle_stats)
ankle_test(test_holm test_holm.cpp LIBS ankle_stats)
ankle_test(test_sobol test_sobol.cpp LIBS ankle_stats)
ankle_test(test_run_statistics test_run_statistics.cpp LIBS ankle_study)
ankle_test(test_sensitivity_inputs test_sensitivity_inputs.cpp LIBS ankle_study)
ankle_test(test_study_plausibility test_study_plausibility.cpp LIBS ankle_study)
