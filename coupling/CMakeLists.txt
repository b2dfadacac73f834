# coupling: DEM-FE exchange (see docs/architecture.md)
