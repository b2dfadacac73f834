# fem: deal.II continuum reference (see docs/architecture.md)
