torshear_add_gtest(common_unit_tests unit
  csv_table_test.cc
  csv_writer_test.cc
  keywords_test.cc
  inputs_record_test.cc
  process_pool_test.cc
  file_checksum_test.cc
)
target_link_libraries(common_unit_tests torshear_common)
