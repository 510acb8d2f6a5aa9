// Embeds ocmb as a controller would: loads the UW hexapod from its file
// (ocmb::io), analyses strut 4's top stuck (ocmb::core) and runs one cycle.
#include <ocmb/analysis/analysis.hpp>
#include <ocmb/control/controller.hpp>
#include <ocmb/io/load/load.hpp>

#include <iostream>

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  const ocmb::io::LoadedMechanism loaded = ocmb::io::LoadMechanismFile(argv[1]);
  const ocmb::Mechanism& m = loaded.mechanism;
  const ocmb::FaultSet faults = ocmb::ParseFaultList(m, "strut4-top");
  const ocmb::Analysis a = ocmb::Analyze(m, faults);
  ocmb::Controller controller(m, faults);
  controller.SetPose(loaded.pose);
  const ocmb::CycleMaps& c = controller.Evaluate();
  std::cout << "dof " << a.dof() << " redundant " << a.redundant_constraints() << " cycle dof " << c.dof << "\n";
  return a.dof() == 4 && a.redundant_constraints() == 2 && c.dof == 4 ? 0 : 1;
}
