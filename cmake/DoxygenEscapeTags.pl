#!/usr/bin/perl
# Doxygen INPUT_FILTER. The headers name file-format elements in their comments (AA-SIPP-m's
# <algorithm>, <log>, <map>, ...); Doxygen would read them as unknown HTML, warn, and drop
# them from the page. This writes such a tag as &lt;tag&gt; in comment text outside `code
# spans`, so the page shows what the header shows. Code, code spans and the HTML tags Doxygen
# supports are left alone. Line count is preserved.
use strict;
use warnings;

my %html = map { $_ => 1 } qw(a b big blockquote br caption center cite code dd del dfn div dl dt em font
  h1 h2 h3 h4 h5 h6 hr i img ins kbd li ol p pre q s small span strike strong sub sup table td th tr tt u ul var);

sub escape_text {
    my ($text) = @_;
    my @parts = split /(`[^`]*`)/, $text;
    for my $p (@parts) {
        next if $p =~ /^`/;
        $p =~ s{<(/?)([A-Za-z][\w.]*)((?:\s[^<>]*)?)>}{ $html{lc $2} ? "<$1$2$3>" : "&lt;$1$2$3&gt;" }ge;
    }
    return join '', @parts;
}

my $in_block = 0;    # inside /** ... */ or /*! ... */
while (my $line = <>) {
    if ($in_block) {
        if ($line =~ m{^(.*?\*/)(.*)$}s) {
            $line = escape_text($1) . $2;
            $in_block = 0;
        } else {
            $line = escape_text($line);
        }
    } elsif ($line =~ m{^(.*?)(/\*[*!].*)$}s) {
        my ($code, $comment) = ($1, $2);
        $in_block = $comment !~ m{\*/};
        $line = $code . escape_text($comment);
    } elsif ($line =~ m{^(.*?)(//[/!].*)$}s) {
        $line = $1 . escape_text($2);
    }
    print $line;
}
