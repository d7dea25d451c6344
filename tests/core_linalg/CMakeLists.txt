# Sparse matrix and CHOLMOD solver (core/src/sparse_matrix.cpp, core/src/linear_solver.cpp).
tendril_add_test(test_core_linalg
  SOURCES test_sparse_matrix.cpp test_linear_solver.cpp
  LIBRARIES Eigen3::Eigen)
