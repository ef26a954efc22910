# examples: added with the command-line tool
