# The helpers the other topics' tests share (headers in this folder), tested themselves.
pamor_add_test(test_support test_compare.cpp)
