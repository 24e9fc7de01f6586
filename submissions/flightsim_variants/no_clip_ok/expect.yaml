# never clips its speeds: the simulator clips them
verdict: ok
