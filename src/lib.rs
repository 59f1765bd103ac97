//! railcosim: wind–train–bridge co-simulation with FMI 2.0 units and a master.
