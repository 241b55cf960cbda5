# Vehicles as data and trains of them on the rails through the WRI element (docs/vehicle.md §5):
#
#   readVehicle file                      -> a dict of the file's fields (checked)
#   buildVehicle file x0 zRail ?rails? ?wriOptions? ?perWheel? ?index? ?overrides?
#                                         -> a dict: car bogies centres wheels wri journals mass
#                                            wsX (wheelset x, leading first) index
#   vehicleGravity info g                 -> the loads of gravity on every mass (in a pattern body)
#   vehicleStaticStage vehicles tol ?lateral? ?maxIter? ?g?, vehicleStaticRelease
#                                         -> the static stage on the rails and its release
#   buildTrain files x0 zRail ?rails? ?wriOptions? ?perWheel? ?coupler?
#                                         -> a list of vehicle dicts, the leading vehicle first;
#                                            coupler {k {kx ky kz} c {cx cy cz} h z}: a
#                                            spring-damper between consecutive car bodies
#   trainAxleRows files ?g?               -> the same train as moving loads: {x load vehicle} rows
#                                            (x behind the first axle), a train file's rows for
#                                            trainAxles / trainLoad (docs/trains.md)
#
# x0 is the x of the rearmost wheelset; vehicles run towards +x, wheelset 1 of a vehicle leads.
# rails {leftRail rightRail} gets two WRI elements a wheelset; an empty list puts the vehicle on
# rigid supports (wheelset centres fixed, no wheel nodes: the suspension-frequency check).
# perWheel is a command prefix called with (wheelset number in the train, 1 leading, side) for
# more options of that wheel. Vehicle `index` k takes the tags of vehicle 0 + k * 1000000
# (vehicle 0: car 810000, bogie b 820000 + 100 b, wheelset w centre 830000 + 100 w with wheels
# +1/+2, journals +3/+4, WRI +11/+12; elements from 900000), materials 91 + 10 k …
# 96 + 10 k, and shares the axles' geomTransf 90 (made by vehicle 0). overrides is a dict of
# fields that replace the file's (checked as the file's are).
source [file join [file dirname [info script]] numbers.tcl]

namespace eval vehicleFile {
  # field -> {count kind}: kind positive (> 0), nonNegative (>= 0), finite, word, text
  variable fields {
    name {1 word} layout {1 word} source {-1 text}
    carMass {1 positive} carInertia {3 positive} hCar {1 finite}
    bogieMass {1 positive} bogieInertia {3 positive} hBogie {1 finite}
    halfPivots {1 positive} halfWheelbase {1 positive}
    wheelMass {1 positive} centreMass {1 positive} spinInertia {1 positive} r0 {1 positive}
    yWheel {1 positive} axle {6 positive}
    yJournal {1 positive} primaryK {3 positive} primaryC {3 nonNegative}
    ySecondary {1 positive} hSecondary {1 finite} secondaryK {3 positive} secondaryC {3 nonNegative}
    couplingGap {1 nonNegative} plane {1 word}
  }
  variable layouts {twoBogieCar}
  # Optional fields and their defaults. plane: 3d (every body free), or vertical — a vehicle whose
  # source gives its vertical plane alone (docs/vehicle.md §7): every body held laterally and in
  # roll and yaw (wheelsets: lateral and yaw), so that the assumed lateral data do not act.
  variable defaults {plane 3d}
  variable planes {3d vertical}
}

# One field's value checked: its count and kind (where names the file and line).
proc vehicleFieldValue {where key words} {
  variable ::vehicleFile::fields
  if {![dict exists $fields $key]} {
    error "readVehicle: $where: unknown field '$key' (expected one of [join [lsort [dict keys $fields]] {, }])"
  }
  lassign [dict get $fields $key] count kind
  if {$kind eq "text"} { return [join $words] }
  if {[llength $words] != $count} {
    error "readVehicle: $where: $key needs $count value[expr {$count > 1 ? "s" : ""}], got [llength $words]"
  }
  foreach w $words {
    if {$kind eq "word"} continue
    if {![isFiniteNumber $w]} { error "readVehicle: $where: $key: '$w' is not a finite number" }
    if {$kind eq "positive" && !($w > 0)} { error "readVehicle: $where: $key must be > 0, got $w" }
    if {$kind eq "nonNegative" && $w < 0} { error "readVehicle: $where: $key must be >= 0, got $w" }
  }
  if {$count == 1} { return [lindex $words 0] }
  return $words
}

proc readVehicle {file} {
  variable ::vehicleFile::fields
  variable ::vehicleFile::layouts
  if {![file isfile $file] || ![file readable $file]} { error "readVehicle: cannot read vehicle file '$file'" }
  set h [open $file]; set text [read $h]; close $h
  set v [dict create]; set lineNo 0
  foreach line [split $text \n] {
    incr lineNo
    set k [string first # $line]
    if {$k >= 0} { set line [string range $line 0 [expr {$k - 1}]] }
    set line [string trim $line]
    if {$line eq ""} continue
    set key [lindex [split $line] 0]
    set rest [string trim [string range $line [string length $key] end]]
    set where "$file line $lineNo"
    if {[dict exists $v $key]} { error "readVehicle: $where: $key is given twice" }
    # (not expr's ?: — a word "nan" would make it fail with a bare "domain error")
    if {[dict exists $fields $key] && [lindex [dict get $fields $key] 1] eq "text"} {
      set words [list $rest]
    } else {
      set words [regexp -all -inline {\S+} $rest]
    }
    dict set v $key [vehicleFieldValue $where $key $words]
  }
  variable ::vehicleFile::defaults
  variable ::vehicleFile::planes
  foreach key [dict keys $fields] {
    if {[dict exists $v $key]} continue
    if {[dict exists $defaults $key]} { dict set v $key [dict get $defaults $key]; continue }
    error "readVehicle: $file: missing field '$key'"
  }
  if {[dict get $v plane] ni $planes} {
    error "readVehicle: $file: plane '[dict get $v plane]' is not one of [join $planes {, }]"
  }
  if {[dict get $v layout] ni $layouts} {
    error "readVehicle: $file: layout '[dict get $v layout]' is not one of [join $layouts {, }]"
  }
  return $v
}

# The mass of a vehicle: car, two bogies, four wheelsets (two wheel nodes and the centre each).
proc vehicleMass {v} {
  dict with v {
    return [expr {$carMass + 2 * $bogieMass + 4 * (2 * $wheelMass + $centreMass)}]
  }
}

# A vehicle's length from its first to its last axle.
proc vehicleAxleSpan {v} {
  expr {2 * ([dict get $v halfPivots] + [dict get $v halfWheelbase])}
}

# The axle span of `cars` such vehicles one behind the other (buildTrain's spacing): from the
# first car's first axle to the last car's last.
proc trainAxleSpan {v cars} {
  expr {$cars * [vehicleAxleSpan $v] + ($cars - 1) * [dict get $v couplingGap]}
}

# The approach rails a whole crossing of that train needs beyond each abutment
# (examples/vehicle/train.tcl: the train starts and ends 5 m off the bridge, 3 m to spare).
proc wholeCrossingApproach {v cars} {
  expr {[trainAxleSpan $v $cars] + 8.0}
}

proc buildVehicle {file x0 zRail {rails {}} {wriOptions {}} {perWheel {}} {index 0} {overrides {}}} {
  set v [readVehicle $file]
  dict for {key value} $overrides {
    dict set v $key [vehicleFieldValue "buildVehicle override" $key $value]
  }
  foreach {name value} [list x0 $x0 zRail $zRail] {
    if {![isFiniteNumber $value] || abs($value) >= 1e6} {
      error "buildVehicle: $name must be a finite number (m), got '$value'"
    }
  }
  if {![string is integer -strict $index] || $index < 0 || $index > 999} {
    error "buildVehicle: index must be an integer in \[0, 999\], got '$index'"
  }
  dict with v {}
  set T [expr {$index * 1000000}]
  set rigid [expr {[llength $rails] == 0}]
  foreach i {0 1 2} {
    uniaxialMaterial Elastic [expr {91 + 10 * $index + $i}] [lindex $primaryK $i] [lindex $primaryC $i]
    uniaxialMaterial Elastic [expr {94 + 10 * $index + $i}] [lindex $secondaryK $i] [lindex $secondaryC $i]
  }
  set matP [expr {91 + 10 * $index}]; set matS [expr {94 + 10 * $index}]
  if {!$rigid && $index == 0} { geomTransf Linear 90 0 0 1 }
  set ele [expr {900000 + $T}]
  set xCar [expr {$x0 + $halfWheelbase + $halfPivots}]
  set car [expr {810000 + $T}]
  node $car $xCar 0.0 [expr {$zRail + $hCar}] -mass $carMass $carMass $carMass {*}$carInertia
  # plane vertical: lateral, roll and yaw held (wheelsets: lateral and yaw; wheels: lateral)
  set held [expr {$plane eq "vertical" ? 1 : 0}]
  if {$held} { fix $car 0 1 0 1 0 1 }
  set info [dict create index $index file $file car $car mass [vehicleMass $v] plane $plane bogies {} centres {} \
      wheels {} wri {} journals {} wsX {} masses [dict create car $carMass bogie $bogieMass \
      wheel $wheelMass centre $centreMass]]
  set zAxle [expr {$zRail + $r0}]
  set zSec [expr {$zRail + $hSecondary}]
  foreach b {1 2} {
    set xb [expr {$xCar + ($b == 1 ? 1 : -1) * $halfPivots}]
    set bogie [expr {820000 + $T + 100 * $b}]
    node $bogie $xb 0.0 [expr {$zRail + $hBogie}] -mass $bogieMass $bogieMass $bogieMass {*}$bogieInertia
    if {$held} { fix $bogie 0 1 0 1 0 1 }
    dict lappend info bogies $bogie
    # secondary: one spring-damper per side at (xb, +-ySecondary, hSecondary), rigid to both CGs
    foreach side {1 2} y [list $ySecondary [expr {-$ySecondary}]] {
      set nb [expr {$bogie + 20 + $side}]
      set nc [expr {$car + 10 * $b + $side}]
      node $nb $xb $y $zSec
      node $nc $xb $y $zSec
      rigidLink beam $bogie $nb
      rigidLink beam $car $nc
      element zeroLength [incr ele] $nb $nc -mat $matS [expr {$matS + 1}] [expr {$matS + 2}] -dir 1 2 3
    }
    foreach a {1 2} {
      set w [expr {2 * ($b - 1) + $a}]   ;# 1 leading ... 4 trailing
      set xw [expr {$xb + ($a == 1 ? 1 : -1) * $halfWheelbase}]
      dict lappend info wsX $xw
      set c [expr {830000 + $T + 100 * $w}]
      if {$rigid} {
        node $c $xw 0.0 $zAxle
        fix $c 1 1 1 1 1 1
      } else {
        node $c $xw 0.0 $zAxle -mass $centreMass $centreMass $centreMass 0.0 $spinInertia 0.0
        node [expr {$c + 1}] $xw $yWheel $zAxle -mass $wheelMass $wheelMass $wheelMass 0.0 0.0 0.0
        node [expr {$c + 2}] $xw [expr {-$yWheel}] $zAxle -mass $wheelMass $wheelMass $wheelMass 0.0 0.0 0.0
        element elasticBeamColumn [incr ele] $c [expr {$c + 1}] {*}$axle 90
        element elasticBeamColumn [incr ele] $c [expr {$c + 2}] {*}$axle 90
        # the speed is prescribed through the moving contact station
        fix $c 1 $held 0 0 0 $held
        if {$held} { fix [expr {$c + 1}] 0 1 0 0 0 0; fix [expr {$c + 2}] 0 1 0 0 0 0 }
        lassign $rails left right
        foreach side {left right} wheel [list [expr {$c + 1}] [expr {$c + 2}]] rail [list $left $right] {
          set more [expr {$perWheel eq "" ? {} : [{*}$perWheel [expr {4 * $index + $w}] $side]}]
          set tag [expr {$c + 10 + ($side eq "left" ? 1 : 2)}]
          element WRI $tag $wheel -rail {*}$rail -side $side -r0 $r0 {*}$wriOptions {*}$more
          dict lappend info wheels $wheel
          dict lappend info wri $tag
        }
      }
      dict lappend info centres $c
      # primary: one spring-damper per axle box at (xw, +-yJournal, r0)
      foreach side {1 2} y [list $yJournal [expr {-$yJournal}]] {
        set nj [expr {$c + 2 + $side}]
        set nb [expr {$bogie + 10 + 2 * ($a - 1) + $side}]
        node $nj $xw $y $zAxle
        node $nb $xw $y $zAxle
        rigidLink beam $c $nj
        rigidLink beam $bogie $nb
        dict lappend info journals $nj
        element zeroLength [incr ele] $nj $nb -mat $matP [expr {$matP + 1}] [expr {$matP + 2}] -dir 1 2 3
      }
    }
  }
  return $info
}

# Gravity on every mass of a built vehicle (inside a pattern body).
proc vehicleGravity {info g} {
  set m [dict get $info masses]
  load [dict get $info car] 0 0 [expr {-[dict get $m car] * $g}] 0 0 0
  foreach b [dict get $info bogies] { load $b 0 0 [expr {-[dict get $m bogie] * $g}] 0 0 0 }
  foreach c [dict get $info centres] {
    load $c 0 0 [expr {-[dict get $m centre] * $g}] 0 0 0
    load [expr {$c + 1}] 0 0 [expr {-[dict get $m wheel] * $g}] 0 0 0
    load [expr {$c + 2}] 0 0 [expr {-[dict get $m wheel] * $g}] 0 0 0
  }
}

# The static stage of built vehicles on their rails (docs/vehicle.md §4): gravity on every mass
# (pattern 1), each wheelset's spin held and, when `lateral` is a number, its centre held that far
# to the side (pattern 2: the 1 mm misalignment, or 0.0 to hold it), Newton in ten load steps of
# 0.1 to NormUnbalance tol within maxIter iterations (UmfPack). Returns analyze's result.
proc vehicleStaticStage {vehicles tol {lateral ""} {maxIter 30} {g 9.81}} {
  timeSeries Linear 1
  pattern Plain 1 1 { foreach car $vehicles { vehicleGravity $car $g } }
  pattern Plain 2 1 {
    foreach car $vehicles {
      foreach c [dict get $car centres] {
        if {$lateral ne ""} { sp $c 2 $lateral }
        sp $c 5 0.0
      }
    }
  }
  constraints Transformation; numberer RCM; system UmfPack
  test NormUnbalance $tol $maxIter; algorithm Newton; integrator LoadControl 0.1
  analysis Static
  return [analyze 10]
}

# After vehicleStaticStage, for the transient: the loads kept, the holds of pattern 2 released,
# the static analysis wiped.
proc vehicleStaticRelease {} {
  loadConst -time 0.0
  remove loadPattern 2
  wipeAnalysis
}

# A train: the vehicle files in running order (the first leads), placed from the rear — the last
# vehicle's rearmost wheelset at x0 — each car's first axle couplingGap (of the car behind it)
# ahead of the next car's last. Without `coupler` each car runs on its own suspension; with it,
# consecutive car bodies are joined half-way between their facing axles, h above the rail top,
# by a spring-damper (k, c per global direction x y z) between two nodes rigidly tied to the two
# bodies: car + 32 (rear of the car ahead) and car + 31 (front of the car behind), element
# 900099 + index · 10⁶ and materials 97–99 + 10 · index of the car behind.
proc buildTrain {files x0 zRail {rails {}} {wriOptions {}} {perWheel {}} {coupler {}}} {
  if {[llength $files] == 0} { error "buildTrain: no vehicles" }
  if {[llength $files] > 999} { error "buildTrain: at most 999 vehicles, got [llength $files]" }
  if {$coupler ne ""} { set coupler [checkCoupler $coupler] }
  set n [llength $files]
  # rear to front: vehicle k (0 leads) starts where the one behind it ends
  set starts [lrepeat $n 0.0]
  set x $x0
  for {set k [expr {$n - 1}]} {$k >= 0} {incr k -1} {
    set v [readVehicle [lindex $files $k]]
    lset starts $k $x
    if {$k > 0} { set x [expr {$x + [vehicleAxleSpan $v] + [dict get $v couplingGap]}] }
  }
  set infos {}
  for {set k 0} {$k < $n} {incr k} {
    lappend infos [buildVehicle [lindex $files $k] [lindex $starts $k] $zRail $rails $wriOptions $perWheel $k]
  }
  if {$coupler ne ""} {
    for {set k 1} {$k < $n} {incr k} { coupleCars [lindex $infos [expr {$k - 1}]] [lindex $infos $k] $zRail $coupler }
  }
  return $infos
}

# A coupler spec checked: k and c three values each (N/m > 0, N s/m >= 0), h a height (m).
proc checkCoupler {spec} {
  if {[catch {dict size $spec}] || [lsort [dict keys $spec]] ne {c h k}} {
    error "buildTrain: coupler must be {k {kx ky kz} c {cx cy cz} h height}, got '$spec'"
  }
  foreach key {k c} {
    set vals [dict get $spec $key]
    if {[llength $vals] != 3} { error "buildTrain: coupler $key needs 3 values (x y z), got '$vals'" }
    foreach w $vals {
      if {![isFiniteNumber $w] || ($key eq "k" ? !($w > 0) : $w < 0)} {
        error "buildTrain: coupler $key: '$w' must be a finite number [expr {$key eq "k" ? "> 0 (N/m)" : ">= 0 (N s/m)"}]"
      }
    }
  }
  if {![isFiniteNumber [dict get $spec h]]} { error "buildTrain: coupler h must be a finite height (m), got '[dict get $spec h]'" }
  return $spec
}

proc coupleCars {ahead behind zRail coupler} {
  set x [expr {0.5 * ([lindex [dict get $ahead wsX] end] + [lindex [dict get $behind wsX] 0])}]
  set z [expr {$zRail + [dict get $coupler h]}]
  set i [dict get $behind index]
  set na [expr {[dict get $ahead car] + 32}]
  set nb [expr {[dict get $behind car] + 31}]
  node $na $x 0.0 $z
  node $nb $x 0.0 $z
  rigidLink beam [dict get $ahead car] $na
  rigidLink beam [dict get $behind car] $nb
  set mats {}
  foreach d {0 1 2} {
    set m [expr {97 + 10 * $i + $d}]
    uniaxialMaterial Elastic $m [lindex [dict get $coupler k] $d] [lindex [dict get $coupler c] $d]
    lappend mats $m
  }
  element zeroLength [expr {900099 + 1000000 * $i}] $na $nb -mat {*}$mats -dir 1 2 3
}

# The axles of a train of vehicles as moving loads (docs/trains.md, a train file's rows): by the
# statics of the symmetric layout each wheelset carries its own mass, half its bogie's and a
# quarter of the car body's, × g. Positions from the leading axle backwards, as buildTrain
# places them.
proc trainAxleRows {files {g 9.81}} {
  if {[llength $files] == 0} { error "trainAxleRows: no vehicles" }
  set rows {}
  set x 0.0; set k 0
  foreach f $files {
    set v [readVehicle $f]
    incr k
    set span [vehicleAxleSpan $v]
    dict with v {}
    set axleLoad [expr {($carMass / 4.0 + $bogieMass / 2.0 + 2 * $wheelMass + $centreMass) * $g}]
    foreach off [list 0.0 [expr {2 * $halfWheelbase}] [expr {2 * $halfPivots}] $span] {
      lappend rows [list [expr {$x + $off}] $axleLoad $k]
    }
    set x [expr {$x + $span + $couplingGap}]
  }
  return $rows
}
