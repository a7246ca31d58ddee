# sorted_rows(FILE OUT): the rows of a CSV result without its header, sorted, as a list in OUT:
# two runs that find the same boxes in another order give the same list.
function(sorted_rows file out)
  file(STRINGS ${file} rows)
  list(POP_FRONT rows)  # the header
  list(SORT rows)
  set(${out} "${rows}" PARENT_SCOPE)
endfunction()
