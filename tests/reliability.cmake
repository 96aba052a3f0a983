# reliability_oom: test_reliability --oom runs the pipeline in forked children whose address
# space is bounded with setrlimit(RLIMIT_AS): each must return HB_OK or HB_ERR_OUT_OF_MEMORY,
# never die by a signal (see tests/test_reliability.c). Sanitizer builds skip it (exit 77).
if(TARGET test_reliability)
  add_test(NAME reliability_oom COMMAND test_reliability --oom)
  set_tests_properties(reliability_oom PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
