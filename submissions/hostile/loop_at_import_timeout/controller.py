from hoverpd import hover_command
while True:
    pass
