# The relieved-pass check's arms compared (run.sh compare): reads every committed run file
# runs-ARM/fidelity-K.json given on the command line and prints, per arm, the packings' mean
# and sample standard deviation of F_N, F_R, SE and CPU seconds, then each arm X against each
# arm Y before it (B - A, C - A, C - B): the difference of the means in per cent of Y's and in
# standard errors of that difference, s.e. = sqrt(sd_Y^2/n_Y + sd_X^2/n_X) (the arms cut blocks of different sizes,
# so their seed k are different packings: no pairing), with the Welch–Satterthwaite degrees of
# freedom of that s.e. and the two-sided 5 % point of Student's t at them (linear between whole
# df, a little above the exact point: conservative); a difference is significant at 5 % when |d|/s.e. exceeds it ("*").
# With one packing in an arm its sd is unknown and none of these is printed.
BEGIN { CPU = 4 }  # val[arm, k, 1..3]: F_N, F_R, SE; 4: CPU seconds
function arm_of(path,   parts, n) {  # runs-B/fidelity-1.json -> B
  n = split(path, parts, "/")
  sub(/^runs-/, "", parts[n - 1])
  return parts[n - 1]
}
FNR == 1 { arm = arm_of(FILENAME); n[arm]++; k = n[arm]; in_values = 0; arms[arm] = 1 }
/"cpu_seconds":/ { v = $2; sub(/,$/, "", v); val[arm, k, CPU] = v + 0 }  # metric 4, after F_N, F_R, SE
/"values": \[/ { in_values = 1; m = 0; next }
in_values && /\]/ { in_values = 0; next }
in_values {
  v = $1; sub(/,$/, "", v)
  if (v !~ /^-?[0-9.]+([eE][-+]?[0-9]+)?$/) {  # a null or a string would read as 0
    printf "compare.awk: %s: a value of the run is not a number (%s)\n", FILENAME, v > "/dev/stderr"
    failed = 1; exit 1
  }
  val[arm, k, ++m] = v + 0
}
function t975(df,   t, k) {  # Student's t, two-sided 5 %, at df degrees of freedom (df >= 1)
  split("12.706 4.303 3.182 2.776 2.571 2.447 2.365 2.306 2.262 2.228 2.201 2.179", t, " ")
  if (df >= 12) return 2.179  # 12 df and more: within 9 % of the normal law's 1.96, on the safe side
  k = int(df)
  return t[k] + (df - k) * (t[k + 1] - t[k])
}
function mean(a, j,   s, i) { s = 0; for (i = 1; i <= n[a]; i++) s += val[a, i, j]; return s / n[a] }
function sd(a, j,   s, i, d, mu) {
  if (n[a] < 2) return -1
  mu = mean(a, j); s = 0
  for (i = 1; i <= n[a]; i++) { d = val[a, i, j] - mu; s += d * d }
  return sqrt(s / (n[a] - 1))
}
END {
  if (failed) exit 1
  name[1] = "F_N kN"; name[2] = "F_R kN"; name[3] = "SE kWh/m3"
  # the arms in order of their names, A first (awk has no sort: the letters in turn)
  printf "%-4s %-3s %-24s %-24s %-24s %s\n", "arm", "n", name[1] " mean sd", name[2] " mean sd", name[3] " mean sd", "CPU s"
  for (c = 65; c <= 90; c++) {
    a = sprintf("%c", c); if (!(a in arms)) continue
    line = sprintf("%-4s %-3d", a, n[a])
    for (j = 1; j <= 3; j++)
      line = line sprintf(" %-24s", sd(a, j) < 0 ? sprintf("%.3f", mean(a, j)) : sprintf("%.3f sd %.3f (%.1f %%)", mean(a, j), sd(a, j), 100 * sd(a, j) / mean(a, j)))
    print line sprintf(" %.0f", mean(a, CPU))
  }
  for (c = 66; c <= 90; c++) {
    a = sprintf("%c", c); if (!(a in arms)) continue
    for (r = 65; r < c; r++) {
      b = sprintf("%c", r); if (!(b in arms)) continue
      line = sprintf("%s - %s:", a, b)
      for (j = 1; j <= 3; j++) {
        d = mean(a, j) - mean(b, j)
        se = -1
        if (sd(a, j) >= 0 && sd(b, j) >= 0) {
          va = sd(a, j)^2 / n[a]; vb = sd(b, j)^2 / n[b]; se = sqrt(va + vb)
          if (se > 0) df = (va + vb)^2 / (va^2 / (n[a] - 1) + vb^2 / (n[b] - 1))  # both sd 0: no s.e.
        }
        line = line sprintf("  %s %+.1f %%", name[j], 100 * d / mean(b, j))
        if (se > 0)
          line = line sprintf(" (%.2f s.e., df %.1f, t5%% %.2f%s)", d / se, df, t975(df), (d < 0 ? -d : d) / se > t975(df) ? " *" : "")
      }
      print line sprintf("  CPU %.2fx", mean(a, CPU) / mean(b, CPU))
    }
  }
}
