# docs/case-reference.md is generated from the schema: `uwblast schema` must reproduce it.
execute_process(COMMAND ${UWB} schema OUTPUT_VARIABLE gen RESULT_VARIABLE rc)
file(READ ${DOC} doc)
string(FIND "${doc}" "${gen}" pos)
if(NOT rc EQUAL 0 OR pos EQUAL -1)
  message(FATAL_ERROR "docs/case-reference.md is out of date: run scripts/gen-docs.sh")
endif()
