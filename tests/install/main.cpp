// Embeds the core as a controller would: the cubic hexapod with strut 4's top stuck.
#include <ocmb/analysis.hpp>
#include <ocmb/hexapod.hpp>

#include <iostream>

int main() {
  const ocmb::HexapodSpec spec = ocmb::MakeCubicHexapod(100, 0.1, ocmb::JointType::kSpherical,
                                                        ocmb::JointType::kSpherical);
  const ocmb::Mechanism m = ocmb::BuildHexapod(spec, spec.home);
  const ocmb::Analysis a = ocmb::Analyze(m, ocmb::ParseFaultList(m, "strut4-top"));
  std::cout << "dof " << a.dof << " redundant " << a.redundant_constraints << "\n";
  return a.dof == 4 && a.redundant_constraints == 2 ? 0 : 1;
}
