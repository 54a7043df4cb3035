// An integrator's use of the installed DDS component: Unitree's CRC test vector through the
// installed headers (the idlc-generated types included) and library.
#include <cstdio>

#include <pamor/dds/crc.hpp>
#include <pamor/dds/messages.hpp>

int main() {
  pamor::runtime::JointCommand c;
  for (int i = 0; i < 29; ++i) {
    c.q[i] = 0.01f * float(i);
    c.kp[i] = 40.0f;
    c.kd[i] = 1.0f;
    c.enabled[i] = true;
  }
  pamor::dds::LowCmd m;
  pamor::dds::fill_lowcmd(c, pamor::runtime::CommandMode::lowcmd, 0, 5, m);
  std::printf("dds crc %08x\n", unsigned(m.crc));
  return m.crc == 0x6CA2FB6Cu ? 0 : 1;
}
