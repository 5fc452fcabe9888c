shadebake_test(io_test
  SOURCES io_test.cpp
  LIBS bake_io)
