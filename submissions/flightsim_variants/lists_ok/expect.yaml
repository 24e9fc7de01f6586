# returns plain lists for the speeds and the flat outputs
verdict: ok
