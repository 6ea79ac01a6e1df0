//! Small numerical tools: root finding, quadrature, ODE integration.
