# `uwblast check` on a case with three mistakes: three errors with file:line, non-zero exit.
execute_process(COMMAND ${UWB} check ${CASE} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
message("${err}")
if(rc EQUAL 0)
  message(FATAL_ERROR "check accepted a bad case")
endif()
foreach(pat "bad_case.toml:5:1: key 'bubble.radus': unknown key in \\[bubble\\] \\(did you mean 'radius'\\?\\)"
            "bad_case.toml:6:16: key 'bubble.gas_pressure': value \"high\" has the wrong type; expected real in Pa"
            "bad_case.toml:7:17: key 'bubble.max_time_step': value -1e-06 out of range; allowed: > 0 s"
            "3 error\\(s\\)")
  if(NOT err MATCHES "${pat}")
    message(FATAL_ERROR "missing diagnostic: ${pat}")
  endif()
endforeach()
