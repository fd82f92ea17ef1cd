add_executable(vs-moments vs_moments.cpp)
target_link_libraries(vs-moments PRIVATE vservo::host vservo::hal_posix)
vservo_warnings(vs-moments)

add_executable(vs-dbc vs_dbc.cpp)
target_link_libraries(vs-dbc PRIVATE vservo::dbc)
vservo_warnings(vs-dbc)
