# cases: the paper's bed and the validation cases; small tools their run scripts use.
add_subdirectory(tools)
