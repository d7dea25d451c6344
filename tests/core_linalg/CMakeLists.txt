# Sparse matrix and the CHOLMOD and UMFPACK solvers (core/src/sparse_matrix.cpp, linear_solver.cpp, umfpack_lu.cpp).
tendril_add_test(test_core_linalg
  SOURCES test_sparse_matrix.cpp test_linear_solver.cpp test_lu_solver.cpp
  LIBRARIES Eigen3::Eigen)
# Its own program: it counts the process's threads (test_cholmod_teams.cpp).
find_package(OpenMP REQUIRED COMPONENTS CXX)
tendril_add_test(test_cholmod_teams SOURCES test_cholmod_teams.cpp LIBRARIES Eigen3::Eigen OpenMP::OpenMP_CXX)
