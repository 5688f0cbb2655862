# Network transport for the API (POSIX sockets). Depends on nothing in core:
# the app wires UdpServer's handler to Api::handle.
add_library(facsrig_net STATIC udp_server.cpp)
target_include_directories(facsrig_net PUBLIC ${FACSRIG_INCLUDE_ROOTS})
