# Table generators (the shell and python helpers in this folder need no build).
add_executable(fcm_resistance_table fcm_resistance_table.cpp)
target_link_libraries(fcm_resistance_table PRIVATE fcmcore)
add_executable(fcm_pair_shear fcm_pair_shear.cpp)
target_link_libraries(fcm_pair_shear PRIVATE fcmunbounded)
target_compile_definitions(fcm_pair_shear PRIVATE FCM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
