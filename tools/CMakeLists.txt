# the pamor command line
